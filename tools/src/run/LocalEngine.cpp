#include "run/LocalEngine.hpp"

#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"
#include "run/ProgressBoard.hpp"
#include "run/RunState.hpp"
#include "run/TimeDirectories.hpp"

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

class Pool {
public:
    Pool(const std::vector<fs::path>& cases, const RunOptions& o, std::ostream& out,
         const std::atomic<bool>& stop)
        : cases_(cases), options_(o), board_(out, ProgressBoard::liveFor(out)), stop_(stop) {}

    RunSummary run() {
        std::vector<std::thread> workers;
        for (int i = 0; i < std::max(1, options_.jobs); ++i) workers.emplace_back([this] { work(); });
        monitor();
        for (auto& w : workers) w.join();
        return summary_;
    }

private:
    void say(const std::string& line) { board_.say(line); }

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

    void fail(const fs::path& c, RunState state, const std::string& reason) {
        state.job.clear();  // failed here, not as a SLURM task
        std::string report;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            report = recordFailure(c, state, reason, summary_);
        }
        say(report);
    }

    // One OpenFOAM utility in the case, its output in the solver's log; a
    // failure fails the run, named after the utility.
    bool runStep(const fs::path& c, const std::vector<std::string>& command, const RunState& state) {
        if (runProcess(command, c, c / kSolverLog).exitCode == 0) return true;
        fail(c, state, command.front() + " failed");
        return false;
    }

    // blockMesh and setFields once; decomposePar once per rank count, and
    // again when a serial run went on after the last decomposition. Before a
    // serial run, or a new decomposition, the times that only the processor
    // directories hold (a multi-rank run stopped before it was gathered) are
    // reconstructed: the run resumes from its latest time wherever it is.
    bool mesh(const fs::path& c) {
        std::vector<std::vector<std::string>> steps;
        if (!fs::exists(c / "constant/polyMesh/owner")) {
            steps.push_back({"blockMesh"});
            if (fs::exists(c / "system/setFieldsDict")) steps.push_back({"setFields"});
        }
        const bool decompose = options_.ranks > 1 && needsDecomposition(c, options_.ranks);
        if ((options_.ranks <= 1 || decompose) && newestInProcessors(c)) steps.push_back(reconstructCommand());
        if (decompose) {
            writeDecomposeParDict(c, options_.ranks);
            steps.push_back({"decomposePar", "-force"});
        }
        for (const auto& step : steps) {
            if (!runStep(c, step, readRunState(c))) return false;
        }
        return true;
    }

    // The fields of a multi-rank run, gathered into the case's time
    // directories for ParaView and post-processing; the processor
    // directories stay, for a resume. A run that ended before its first
    // write has nothing to gather (reconstructPar would fail on it).
    bool reconstruct(const fs::path& c, const RunState& state) {
        return options_.ranks <= 1 || !hasWrittenTimes(c / "processor0") ||
               runStep(c, reconstructCommand(), state);
    }

    void runOne(const fs::path& c) {
        RunState state = readRunState(c);
        const std::string name = c.filename().string();
        std::optional<std::string> settled;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            settled = settledBefore(c, state, options_.retryFailed, summary_);
        }
        if (settled) {
            say(*settled);
            return;
        }
        if (!state.job.empty() && state.status != RunStatus::Failed) {
            say(fmt::format("{}: submitted to SLURM as job {}; follow it with --engine slurm "
                            "(or delete {} to run it here)",
                            name, state.job, (c / "run-state").string()));
            return;
        }
        if (state.status == RunStatus::Running && !isStale(state)) {
            say(fmt::format("{}: running in another process (pid {}); left alone", name, state.pid));
            return;
        }
        if (!mesh(c)) return;
        for (const auto& line : setAsideTornTimes(c)) say(fmt::format("{}: {}", name, line));
        say(fmt::format("{}: {}", name, state.status == RunStatus::Running ? "resuming" : "starting"));
        const auto start = std::chrono::steady_clock::now();
        const std::vector<std::string> command =
            options_.ranks > 1
                ? std::vector<std::string>{"mpirun", "--allow-run-as-root", "-np",
                                           std::to_string(options_.ranks), "-x", "WM_PROJECT_DIR",
                                           options_.solver, "-parallel"}
                : std::vector<std::string>{options_.solver};
        const int pid = startProcess(command, c, c / kSolverLog);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            running_[c] = pid;
        }
        state.status = RunStatus::Running;
        state.pid = pid;
        state.job.clear();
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
            if (!reconstruct(c, state)) return;
            state.status = RunStatus::Done;
            state.message.clear();
            writeRunState(c, state);
            say(fmt::format("{}: done in {:.0f} s", name, state.wallSeconds));
            std::lock_guard<std::mutex> lock(mutex_);
            ++summary_.done;
        } else {
            fail(c, state, exitReport(exitCode));
        }
    }

    // mpirun and the shell report a process killed by signal N as 128 + N.
    std::string exitReport(int exitCode) const {
        std::string text = fmt::format("{} exited with status {}", options_.solver, exitCode);
        if (exitCode > 128) {
            text += fmt::format(" (killed by signal {}{})", exitCode - 128, options_.ranks > 1 ? ", one rank or all" : "");
        }
        return text;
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
                if (finishedWorkers_ == std::max(1, options_.jobs)) break;
                running = running_;
            }
            if (stop_ && !forwarded) {
                for (const auto& [c, pid] : running) ::kill(pid, SIGINT);
                forwarded = true;
            }
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastReport).count() >= options_.progressSeconds) {
                std::vector<std::pair<std::string, std::string>> rows;
                for (const auto& [c, pid] : running) rows.emplace_back(c.filename().string(), c.string());
                board_.show(rows);
                lastReport = now;
            }
        }
        board_.show({});
    }

    const std::vector<fs::path>& cases_;
    const RunOptions& options_;
    ProgressBoard board_;
    const std::atomic<bool>& stop_;
    std::mutex mutex_;
    std::size_t nextCase_ = 0;
    int finishedWorkers_ = 0;
    std::map<fs::path, int> running_;
    RunSummary summary_;
};

}  // namespace

RunSummary runCasesLocally(const std::vector<fs::path>& cases, const RunOptions& options,
                           std::ostream& out, const std::atomic<bool>& stop) {
    Pool pool(cases, options, out, stop);
    return pool.run();
}

}  // namespace gc
