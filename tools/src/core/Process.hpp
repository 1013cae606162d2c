// Runs external programs (gnuplot now; OpenFOAM utilities and solvers later)
// without a shell, so arguments need no quoting.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct ProcessResult {
    int exitCode = -1;   // exit status, or 128 + signal number
};

// Runs argv[0] (looked up in PATH) with its output appended to `log`, in `cwd`.
// Throws Failure when the program cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                         const std::filesystem::path& log);

// True when `program` is found in PATH (or is an executable path).
bool programAvailable(const std::string& program);

// The last `lines` lines of a text file (for failure reports).
std::string tailOfFile(const std::filesystem::path& path, int lines);

}  // namespace gc
