#include "run/CaseLock.hpp"

#include "common/Errors.hpp"
#include "common/Table.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <thread>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string hostName() {
    char name[256] = {};
    return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown host";
}

std::string holderLine() {
    const std::time_t now = std::time(nullptr);
    return fmt::format("pid {} on {} since {:%Y-%m-%d %H:%M:%S} UTC\n", ::getpid(), hostName(),
                       fmt::gmtime(now));
}

}  // namespace

fs::path caseLockFile(const fs::path& caseDir) { return caseDir / ".collapse-lock"; }

std::optional<CaseLock> CaseLock::tryTake(const fs::path& caseDir) {
    const fs::path file = caseLockFile(caseDir);
    // Close-on-exec: the solvers a driver starts must not hold the locks of
    // the other cases it drives
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw Failure(fmt::format("cannot open the lock {}: {}", file.string(), std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        ::close(fd);
        if (error == EWOULDBLOCK) return std::nullopt;
        throw Failure(fmt::format("cannot lock {}: {}", file.string(), std::strerror(error)));
    }
    const std::string line = holderLine();
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())) {
        const int error = errno;
        ::close(fd);
        throw Failure(fmt::format("cannot write the lock {}: {}", file.string(), std::strerror(error)));
    }
    return CaseLock(fd);
}

std::string CaseLock::holder(const fs::path& caseDir) {
    // The holder writes its line just after it takes the lock: until then
    // the file is empty, half written or an earlier holder's, whose pid is
    // gone. Wait for a line whose pid lives, a second at most.
    std::string text;
    for (int attempt = 0; attempt < 20; ++attempt) {
        text = readTextFile(caseLockFile(caseDir));
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        int pid = 0;
        if (std::sscanf(text.c_str(), "pid %d on ", &pid) == 1 && pid > 0 && ::kill(pid, 0) == 0 &&
            text.find(" UTC") != std::string::npos) {
            return text;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return text.empty() ? "another process" : text;
}

CaseLock::CaseLock(CaseLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

CaseLock& CaseLock::operator=(CaseLock&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

CaseLock::~CaseLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace gc
