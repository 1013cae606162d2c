// Runs external programs (gnuplot, OpenFOAM utilities and the solver)
// without a shell, so arguments need no quoting.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct ProcessResult {
    int exitCode = -1;   // exit status, or 128 + signal number
};

// Starts argv[0] (looked up in PATH) with its output appended to `log`, in
// `cwd`; returns its pid. Throws Failure when the program cannot be started.
int startProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                 const std::filesystem::path& log);

// Waits for a started process.
ProcessResult waitProcess(int pid);

// startProcess, then waitProcess.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                         const std::filesystem::path& log);

// Runs argv (looked up in PATH) in the current directory and returns its
// exit status with what it printed (stdout and stderr together).
struct CapturedOutput {
    int exitCode = -1;
    std::string output;
};
CapturedOutput captureProcess(const std::vector<std::string>& argv);

// True when `program` is found in PATH (or is an executable path).
bool programAvailable(const std::string& program);

// The last `lines` lines of a text file (for failure reports).
std::string tailOfFile(const std::filesystem::path& path, int lines);

}  // namespace gc
