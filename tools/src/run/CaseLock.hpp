// One driver per case directory. Whoever runs a case (`collapse run`, a
// campaign, the local or the SLURM engine) holds <case>/.collapse-lock, an
// exclusive flock(2) for as long as it drives the case, with its pid, host
// and start time written in the file. A second driver on the same case finds
// it held and leaves the case alone, naming the holder. The kernel releases
// the lock when its holder's process ends however it ends (kill -9
// included), so a lock whose holder is gone is simply taken; a solver that
// outlives its killed driver is caught by the run state's pid instead.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace gc {

class CaseLock {
public:
    // The lock of `caseDir` when no other process holds it; nullopt when one
    // does (holder() then says who).
    static std::optional<CaseLock> tryTake(const std::filesystem::path& caseDir);

    // "pid 1234 on node7 since 2026-12-18 03:40:00 UTC", as the holder wrote it.
    static std::string holder(const std::filesystem::path& caseDir);

    CaseLock(CaseLock&& other) noexcept;
    CaseLock& operator=(CaseLock&& other) noexcept;
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;
    ~CaseLock();

private:
    explicit CaseLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

// The lock file's path in a case directory.
std::filesystem::path caseLockFile(const std::filesystem::path& caseDir);

}  // namespace gc
