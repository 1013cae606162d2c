#include "run/SlurmEngine.hpp"

#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"
#include "run/ProgressBoard.hpp"
#include "run/RunState.hpp"
#include "run/Slurm.hpp"
#include "run/TimeDirectories.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <chrono>
#include <ctime>
#include <set>
#include <thread>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string jobOf(const std::string& task) { return task.substr(0, task.find('_')); }

class SlurmCampaign {
public:
    SlurmCampaign(const std::vector<fs::path>& cases, const RunOptions& o, std::ostream& out,
                  const std::atomic<bool>& stop)
        : options_(o), board_(out, ProgressBoard::liveFor(out)), stop_(stop) {
        for (const auto& c : cases) cases_.push_back(fs::absolute(c).lexically_normal());
    }

    RunSummary run() {
        std::vector<fs::path> toSubmit;
        for (const auto& c : cases_) {
            if (classify(c)) toSubmit.push_back(c);
        }
        const auto queue = queuedTasks();
        for (auto it = followed_.begin(); it != followed_.end();) {
            if (queue.count(it->second)) {
                say(fmt::format("{}: queued as {}; following it", name(it->first), it->second));
                ++it;
            } else if (settle(it->first, it->second)) {
                toSubmit.push_back(it->first);  // it ended without a result: resume it
                it = followed_.erase(it);
            } else {
                it = followed_.erase(it);
            }
        }
        if (!toSubmit.empty()) submit(toSubmit);
        if (!options_.slurm.wait) {
            summary_.submitted = static_cast<int>(followed_.size());
            if (!followed_.empty()) say("not waiting: the same command again follows the jobs and collects their states");
            return summary_;
        }
        follow();
        return summary_;
    }

private:
    static std::string name(const fs::path& c) { return c.filename().string(); }

    void say(const std::string& line) { board_.say(line); }

    // Counts what needs nothing; records the tasks to follow. True: submit it.
    bool classify(const fs::path& c) {
        const RunState state = readRunState(c);
        if (const auto settled = settledBefore(c, state, options_.retryFailed, summary_)) {
            say(*settled);
            return false;
        }
        if (state.status == RunStatus::Running && state.job.empty() && !isStale(state)) {
            say(fmt::format("{}: running here in another process (pid {}); left alone", name(c), state.pid));
            return false;
        }
        if (!state.job.empty() && state.status != RunStatus::Failed) {
            followed_[c] = state.job;
            return false;
        }
        return true;
    }

    // task -> SLURM state of every followed task still in the queue.
    std::map<std::string, std::string> queuedTasks() {
        const std::set<std::string> jobs = jobsFollowed();
        if (jobs.empty()) return {};
        const auto answer = captureProcess(
            {"squeue", "-h", "-r", "-j", fmt::format("{}", fmt::join(jobs, ",")), "-o", "%i|%T"});
        if (answer.exitCode != 0) {
            // Jobs that left the queue long ago are unknown to squeue.
            if (answer.output.find("Invalid job id") != std::string::npos) return {};
            throw Failure(fmt::format("squeue failed (exit status {}):\n{}", answer.exitCode, answer.output));
        }
        return parseSqueue(answer.output);
    }

    // The accounting's word on a task, where the cluster keeps accounts.
    static std::string accountedState(const std::string& task) {
        if (!programAvailable("sacct")) return {};
        const auto answer = captureProcess({"sacct", "-n", "-X", "-P", "-j", task, "-o", "State"});
        if (answer.exitCode != 0) return {};
        return answer.output.substr(0, answer.output.find('\n'));
    }

    // A task that left the queue: done or failed from its result file. True
    // when it left no result (its node failed, say): like a local run whose
    // process is gone, it runs again and resumes from its last written time,
    // once per call; a second loss fails it.
    bool settle(const fs::path& c, const std::string& task) {
        RunState state = readRunState(c);
        const auto result = readTaskResult(c);
        if (!result) {
            const std::string accounted = accountedState(task);
            const std::string lost = fmt::format("{} ended without a result{}", task,
                                                 accounted.empty() ? "" : " (sacct: " + accounted + ")");
            if (!resubmitted_.insert(c).second) {
                say(recordFailure(c, state, lost + ", twice", summary_));
                return false;
            }
            say(fmt::format("{}: {}; submitting it again, to resume from its last written time",
                            name(c), lost));
            return true;
        }
        state.exitCode = result->exitCode;
        state.wallSeconds = result->wallSeconds;
        state.pid = 0;
        if (result->exitCode == 0) {
            state.status = RunStatus::Done;
            state.message.clear();
            writeRunState(c, state);
            say(fmt::format("{}: done in {:.0f} s ({})", name(c), state.wallSeconds, task));
            ++summary_.done;
            return false;
        }
        say(recordFailure(c, state, failureReason(*result), summary_));
        return false;
    }

    fs::path scriptDir() const {
        if (!options_.slurm.scriptDir.empty()) return fs::absolute(options_.slurm.scriptDir);
        return cases_.front().parent_path() / "slurm";
    }

    void submit(const std::vector<fs::path>& cases) {
        BatchPlan plan;
        plan.cases = cases;
        plan.ranks = options_.ranks;
        plan.throttle = options_.jobs;
        plan.solver = options_.solver;
        plan.settings = options_.slurm;
        plan.logDir = scriptDir();
        fs::create_directories(plan.logDir);
        for (const auto& c : cases) {
            fs::remove(c / kTaskResult);
            for (const auto& line : setAsideTornTimes(c)) say(fmt::format("{}: {}", name(c), line));
            // The task decides whether to decompose; the dictionary must be this rank count's
            if (options_.ranks > 1) writeDecomposeParDict(c, options_.ranks);
        }
        const fs::path script = plan.logDir / fmt::format("collapse-{}.sh", std::time(nullptr));
        writeFileAtomically(script, batchScript(plan));
        std::vector<std::string> command{"sbatch", "--parsable"};
        command.insert(command.end(), options_.slurm.sbatchArgs.begin(), options_.slurm.sbatchArgs.end());
        command.push_back(script.string());
        const auto answer = captureProcess(command);
        if (answer.exitCode != 0) {
            throw Failure(fmt::format("sbatch {} failed (exit status {}):\n{}", script.string(),
                                      answer.exitCode, answer.output));
        }
        const std::string job = parseJobId(answer.output);
        for (std::size_t i = 0; i < cases.size(); ++i) {
            RunState state = readRunState(cases[i]);
            state.status = RunStatus::Pending;
            state.pid = 0;
            state.message.clear();
            state.job = fmt::format("{}_{}", job, i);
            writeRunState(cases[i], state);
            followed_[cases[i]] = state.job;
        }
        say(fmt::format("submitted {} run{} as job array {} ({}; task logs in {})", cases.size(),
                        cases.size() == 1 ? "" : "s", job, script.string(), plan.logDir.string()));
    }

    // Polls squeue until every followed task has left the queue.
    void follow() {
        auto lastReport = std::chrono::steady_clock::now();
        while (!followed_.empty()) {
            if (stop_) {
                summary_.interrupted += static_cast<int>(followed_.size());
                board_.show({});
                say(fmt::format("stopped following; the jobs stay queued (scancel {} stops them); "
                                "the same command again follows them",
                                fmt::join(jobsFollowed(), " ")));
                return;
            }
            const auto queue = queuedTasks();
            std::vector<fs::path> again;
            for (auto it = followed_.begin(); it != followed_.end();) {
                const auto q = queue.find(it->second);
                if (q == queue.end()) {
                    if (settle(it->first, it->second)) again.push_back(it->first);
                    it = followed_.erase(it);
                    continue;
                }
                noteQueued(it->first, queuedRunStatus(q->second));
                ++it;
            }
            if (!again.empty()) submit(again);
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastReport).count() >= options_.progressSeconds) {
                report(queue);
                lastReport = now;
            }
            sleepWhileRunning(options_.slurm.pollSeconds);
        }
        board_.show({});
    }

    std::set<std::string> jobsFollowed() const {
        std::set<std::string> jobs;
        for (const auto& [c, task] : followed_) jobs.insert(jobOf(task));
        return jobs;
    }

    void noteQueued(const fs::path& c, RunStatus status) {
        RunState state = readRunState(c);
        if (state.status == status) return;
        state.status = status;
        writeRunState(c, state);
        if (status == RunStatus::Running) say(fmt::format("{}: running ({})", name(c), state.job));
    }

    void report(const std::map<std::string, std::string>& queue) {
        std::vector<std::pair<std::string, std::string>> rows;
        for (const auto& [c, task] : followed_) {
            const auto q = queue.find(task);
            if (q != queue.end() && queuedRunStatus(q->second) == RunStatus::Running) {
                rows.emplace_back(name(c), c.string());
            }
        }
        board_.show(rows);
    }

    void sleepWhileRunning(double seconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!stop_ && std::chrono::steady_clock::now() < until) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
    }

    std::vector<fs::path> cases_;
    const RunOptions& options_;
    ProgressBoard board_;
    const std::atomic<bool>& stop_;
    std::map<fs::path, std::string> followed_;  // case -> array task
    std::set<fs::path> resubmitted_;            // lost once in this call already
    RunSummary summary_;
};

}  // namespace

RunSummary runCasesOnSlurm(const std::vector<fs::path>& cases, const RunOptions& options,
                           std::ostream& out, const std::atomic<bool>& stop) {
    for (const char* program : {"sbatch", "squeue"}) {
        if (!programAvailable(program)) {
            throw Failure(fmt::format("--engine slurm needs {} in PATH (SLURM's client commands; "
                                      "on a cluster, load them or run on a login node)",
                                      program));
        }
    }
    SlurmCampaign campaign(cases, options, out, stop);
    return campaign.run();
}

}  // namespace gc
