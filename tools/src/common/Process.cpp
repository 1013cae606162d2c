#include "common/Process.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

namespace gc {

namespace {

[[noreturn]] void execArgv(const std::vector<std::string>& argv) {
    std::vector<char*> cargv;
    for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    ::execvp(cargv[0], cargv.data());
    _exit(127);
}

[[noreturn]] void execInChild(const std::vector<std::string>& argv,
                              const std::filesystem::path& cwd, const std::filesystem::path& log) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0 || ::chdir(cwd.c_str()) != 0) _exit(127);
    // OpenFOAM warns on every path lookup when PWD is not the cwd.
    ::setenv("PWD", cwd.c_str(), 1);
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
    execArgv(argv);
}

}  // namespace

int startProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                 const std::filesystem::path& log) {
    if (argv.empty()) throw std::logic_error("startProcess: empty argv");
    if (!programAvailable(argv[0])) {
        throw Failure(fmt::format("program '{}' not found in PATH", argv[0]));
    }
    const auto absoluteLog = std::filesystem::absolute(log);
    const auto absoluteCwd = std::filesystem::absolute(cwd).lexically_normal();
    const pid_t pid = ::fork();
    if (pid < 0) throw Failure(fmt::format("cannot start {}: {}", argv[0], std::strerror(errno)));
    if (pid == 0) execInChild(argv, absoluteCwd, absoluteLog);
    return pid;
}

ProcessResult waitProcess(int pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw Failure(fmt::format("waiting for process {} failed", pid));
    }
    ProcessResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                         const std::filesystem::path& log) {
    return waitProcess(startProcess(argv, cwd, log));
}

CapturedOutput captureProcess(const std::vector<std::string>& argv) {
    if (argv.empty()) throw std::logic_error("captureProcess: empty argv");
    if (!programAvailable(argv[0])) {
        throw Failure(fmt::format("program '{}' not found in PATH", argv[0]));
    }
    int fds[2];
    if (::pipe(fds) != 0) throw Failure(fmt::format("cannot start {}: no pipe", argv[0]));
    const pid_t pid = ::fork();
    if (pid < 0) throw Failure(fmt::format("cannot start {}: {}", argv[0], std::strerror(errno)));
    if (pid == 0) {
        ::dup2(fds[1], STDOUT_FILENO);
        ::dup2(fds[1], STDERR_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        execArgv(argv);
    }
    ::close(fds[1]);
    CapturedOutput captured;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
        if (n > 0) captured.output.append(buffer, static_cast<std::size_t>(n));
        else if (errno != EINTR) break;
    }
    ::close(fds[0]);
    captured.exitCode = waitProcess(pid).exitCode;
    return captured;
}

bool programAvailable(const std::string& program) {
    if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    }
    return false;
}

std::string tailOfFile(const std::filesystem::path& path, int lines) {
    std::ifstream is(path);
    std::deque<std::string> tail;
    for (std::string line; std::getline(is, line);) {
        tail.push_back(line);
        if (static_cast<int>(tail.size()) > lines) tail.pop_front();
    }
    std::string out;
    for (const auto& l : tail) out += l + "\n";
    return out;
}

}  // namespace gc
