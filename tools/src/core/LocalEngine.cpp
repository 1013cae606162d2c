#include "core/LocalEngine.hpp"

#include "core/Errors.hpp"
#include "core/Process.hpp"
#include "core/RunState.hpp"
#include "core/Table.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace gc {

namespace fs = std::filesystem;

namespace {

const char* kLog = "log.solver";

class Pool {
public:
    Pool(const std::vector<fs::path>& cases, const RunOptions& o, std::ostream& out,
         const std::atomic<bool>& stop)
        : cases_(cases), options_(o), out_(out), stop_(stop) {}

    RunSummary run() {
        std::vector<std::thread> workers;
        for (int i = 0; i < std::max(1, options_.jobs); ++i) workers.emplace_back([this] { work(); });
        monitor();
        for (auto& w : workers) w.join();
        return summary_;
    }

private:
    void say(const std::string& line) {
        std::lock_guard<std::mutex> lock(mutex_);
        fmt::print(out_, "[collapse run] {}\n", line);
        out_.flush();
    }

    bool next(fs::path& c) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (stop_ || nextCase_ >= cases_.size()) return false;
        c = cases_[nextCase_++];
        return true;
    }

    void work() {
        for (fs::path c; next(c);) runOne(c);
        std::lock_guard<std::mutex> lock(mutex_);
        ++finishedWorkers_;
    }

    void recordFailure(const fs::path& c, RunState state, const std::string& reason) {
        state.status = RunStatus::Failed;
        state.pid = 0;
        state.message = reason;
        writeRunState(c, state);
        const std::string tail = tailOfFile(c / kLog, 15);
        say(fmt::format("{}: FAILED: {}\n--- tail of {} ---\n{}---", c.filename().string(), reason,
                        (c / kLog).string(), tail));
        std::lock_guard<std::mutex> lock(mutex_);
        ++summary_.failed;
        summary_.failures.push_back(fmt::format("{}: {}", c.string(), reason));
    }

    // blockMesh and setFields once; decomposePar once per rank count (a
    // simple split along x, as the packaged scotch and metis are dummies).
    bool mesh(const fs::path& c) {
        std::vector<std::vector<std::string>> steps;
        if (!fs::exists(c / "constant/polyMesh/owner")) {
            steps.push_back({"blockMesh"});
            if (fs::exists(c / "system/setFieldsDict")) steps.push_back({"setFields"});
        }
        if (options_.ranks > 1 && !fs::exists(c / fmt::format("processor{}", options_.ranks - 1))) {
            writeFileAtomically(c / "system/decomposeParDict",
                                fmt::format("FoamFile {{ version 2.0; format ascii; class dictionary; "
                                            "object decomposeParDict; }}\nnumberOfSubdomains {0};\n"
                                            "method simple;\ncoeffs {{ n ({0} 1 1); }}\n",
                                            options_.ranks));
            steps.push_back({"decomposePar", "-force"});
        }
        for (const auto& step : steps) {
            if (runProcess(step, c, c / kLog).exitCode != 0) {
                recordFailure(c, readRunState(c), step.front() + " failed");
                return false;
            }
        }
        return true;
    }

    void runOne(const fs::path& c) {
        RunState state = readRunState(c);
        const std::string name = c.filename().string();
        if (state.status == RunStatus::Done) {
            say(name + ": done already");
            std::lock_guard<std::mutex> lock(mutex_);
            ++summary_.done;
            return;
        }
        if (state.status == RunStatus::Failed && !options_.retryFailed) {
            say(fmt::format("{}: failed before ({}); --retry-failed runs it again", name, state.message));
            std::lock_guard<std::mutex> lock(mutex_);
            ++summary_.failed;
            summary_.failures.push_back(fmt::format("{}: {}", c.string(), state.message));
            return;
        }
        if (state.status == RunStatus::Running && !isStale(state)) {
            say(fmt::format("{}: running in another process (pid {}); left alone", name, state.pid));
            return;
        }
        if (!mesh(c)) return;
        say(fmt::format("{}: {}", name, state.status == RunStatus::Running ? "resuming" : "starting"));
        const auto start = std::chrono::steady_clock::now();
        const std::vector<std::string> command =
            options_.ranks > 1
                ? std::vector<std::string>{"mpirun", "--allow-run-as-root", "-np",
                                           std::to_string(options_.ranks), "-x", "WM_PROJECT_DIR",
                                           options_.solver, "-parallel"}
                : std::vector<std::string>{options_.solver};
        const int pid = startProcess(command, c, c / kLog);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            running_[c] = pid;
        }
        state.status = RunStatus::Running;
        state.pid = pid;
        writeRunState(c, state);
        const int exitCode = waitProcess(pid).exitCode;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            running_.erase(c);
        }
        state.pid = 0;
        state.exitCode = exitCode;
        state.wallSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (stop_) {
            state.status = RunStatus::Pending;
            writeRunState(c, state);
            say(name + ": interrupted; pending (a rerun resumes it)");
            std::lock_guard<std::mutex> lock(mutex_);
            ++summary_.interrupted;
        } else if (exitCode == 0) {
            state.status = RunStatus::Done;
            state.message.clear();
            writeRunState(c, state);
            say(fmt::format("{}: done in {:.0f} s", name, state.wallSeconds));
            std::lock_guard<std::mutex> lock(mutex_);
            ++summary_.done;
        } else {
            recordFailure(c, state, fmt::format("{} exited with status {}", options_.solver, exitCode));
        }
    }

    // Progress lines while the workers run; forwards a stop to the solvers.
    void monitor() {
        auto lastReport = std::chrono::steady_clock::now();
        bool forwarded = false;
        while (true) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            std::map<fs::path, int> running;
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (finishedWorkers_ == std::max(1, options_.jobs)) return;
                running = running_;
            }
            if (stop_ && !forwarded) {
                for (const auto& [c, pid] : running) ::kill(pid, SIGINT);
                forwarded = true;
            }
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastReport).count() >= options_.progressSeconds) {
                for (const auto& [c, pid] : running) {
                    say(fmt::format("{}: {}", c.filename().string(), progressLine(c)));
                }
                lastReport = now;
            }
        }
    }

    const std::vector<fs::path>& cases_;
    const RunOptions& options_;
    std::ostream& out_;
    const std::atomic<bool>& stop_;
    std::mutex mutex_;
    std::size_t nextCase_ = 0;
    int finishedWorkers_ = 0;
    std::map<fs::path, int> running_;
    RunSummary summary_;
};

std::string lastValueAfter(const std::string& text, const std::string& key) {
    const auto at = text.rfind(key);
    if (at == std::string::npos) return "?";
    std::istringstream is(text.substr(at + key.size()));
    std::string value;
    is >> value;
    if (!value.empty() && value.back() == ';') value.pop_back();
    return value;
}

std::string readTail(const fs::path& p, std::size_t bytes) {
    std::ifstream is(p, std::ios::binary);
    if (!is) return {};
    is.seekg(0, std::ios::end);
    const auto size = static_cast<std::size_t>(is.tellg());
    is.seekg(static_cast<std::streamoff>(size > bytes ? size - bytes : 0));
    std::ostringstream ss;
    ss << is.rdbuf();
    return ss.str();
}

}  // namespace

int RunOptions::defaultJobs() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string RunOptions::defaultSolver() {
#ifdef GC_SOLVER_DEFAULT
    if (fs::exists(GC_SOLVER_DEFAULT)) return GC_SOLVER_DEFAULT;
#endif
    return "granularTwoPhaseFoam";
}

std::string progressLine(const fs::path& caseDir) {
    const std::string log = readTail(caseDir / kLog, 8192);
    const std::string control = readTail(caseDir / "system/controlDict", 1 << 16);
    return fmt::format("t = {} / {} s, deltaT = {} s, ETA {} s", lastValueAfter(log, "\nTime = "),
                       lastValueAfter(control, "\nendTime"), lastValueAfter(log, "\ndeltaT = "),
                       lastValueAfter(log, "ETA = "));
}

RunSummary runCases(const std::vector<fs::path>& cases, const RunOptions& options,
                    std::ostream& out, const std::atomic<bool>& stop) {
    for (const auto& c : cases) {
        if (!fs::exists(c / "system/controlDict")) {
            throw InputError(fmt::format("{} is not a case directory (no system/controlDict); "
                                         "make one with collapse generate",
                                         c.string()));
        }
    }
    // Debian's OpenFOAM needs this one variable (docs/openfoam-on-debian.md).
    ::setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
    Pool pool(cases, options, out, stop);
    return pool.run();
}

}  // namespace gc
