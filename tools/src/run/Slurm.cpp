#include "run/Slurm.hpp"

#include "common/Errors.hpp"
#include "common/IniFile.hpp"
#include "common/Table.hpp"
#include "run/Engine.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string sbatchLines(const BatchPlan& plan) {
    const auto& s = plan.settings;
    std::string lines = "#SBATCH --job-name=collapse\n";
    lines += fmt::format("#SBATCH --array=0-{}{}\n", plan.cases.size() - 1,
                         plan.throttle > 0 ? fmt::format("%{}", plan.throttle) : "");
    lines += fmt::format("#SBATCH --ntasks={}\n", plan.ranks);
    lines += fmt::format("#SBATCH --output={}\n", (plan.logDir / "collapse-%A_%a.out").string());
    if (!s.partition.empty()) lines += fmt::format("#SBATCH --partition={}\n", s.partition);
    if (!s.account.empty()) lines += fmt::format("#SBATCH --account={}\n", s.account);
    if (!s.timeLimit.empty()) lines += fmt::format("#SBATCH --time={}\n", s.timeLimit);
    return lines;
}

std::string caseArray(const BatchPlan& plan) {
    std::string lines = "cases=(\n";
    for (const auto& c : plan.cases) lines += "    " + shellQuote(c.string()) + "\n";
    return lines + ")\n";
}

// The part every task runs in its case directory.
std::string taskBody(const BatchPlan& plan) {
    std::string body = R"(export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
start=$SECONDS
# The result collapse run reads, written atomically; SLURM stops a task at
# its time limit or on scancel with SIGTERM, which ends here too.
finish() {
    printf 'exit_code=%d\nwall_seconds=%d\nstep=%s\n' "$1" $((SECONDS - start)) "${2:-}" > slurm-result.tmp
    mv -f slurm-result.tmp slurm-result
    exit "$1"
}
trap 'finish 143 stopped' TERM
step() { "$@" >> log.solver 2>&1 || finish $? "$1"; }
if [ ! -f constant/polyMesh/owner ]; then
    step blockMesh
    if [ -f system/setFieldsDict ]; then step setFields; fi
fi
)";
    const std::string solver = shellQuote(plan.solver);
    const std::string gather = fmt::format("step {}", fmt::join(reconstructCommand(), " "));
    // Decided when the task starts, not at submission, so that a requeued
    // task never decomposes over the progress its first start made.
    body += R"(latest() { ls -1 "$1" 2>/dev/null | grep -E '^[0-9.eE+-]+$' | sort -g | tail -n 1; }
later() { awk -v a="${1:-0}" -v b="${2:-0}" 'BEGIN { exit !(a > b + 1e-12) }'; }
)";
    if (plan.ranks > 1) {
        // As the local engine: decompose once per rank count and again when a
        // serial run went on after the last decomposition, gathering first
        // the times only the processor directories hold.
        body += fmt::format("if [ ! -d processor{} ] || [ -d processor{} ] || later \"$(latest .)\" "
                            "\"$(latest processor0)\"; then\n",
                            plan.ranks - 1, plan.ranks);
        body += fmt::format("    if later \"$(latest processor0)\" \"$(latest .)\"; then {}; fi\n", gather);
        body += "    step decomposePar -force\nfi\n";
        body += fmt::format("step srun {} -parallel\n", solver);
        // Nothing to reconstruct when the run ended before its first write
        body += fmt::format("if find processor0 -mindepth 1 -maxdepth 1 -type d ! -name 0 ! -name constant "
                            "! -name '*.torn*' | grep -q .; then {}; fi\n",
                            gather);
    } else {
        // A run stopped on several ranks resumes serially from its latest time
        body += fmt::format("if later \"$(latest processor0)\" \"$(latest .)\"; then {}; fi\n", gather);
        body += fmt::format("step {}\n", solver);
    }
    return body + "finish 0\n";
}

int parseInt(const std::string& text, const fs::path& file, const std::string& key) {
    const auto value = parseNumber(text);
    if (!value) throw Failure(fmt::format("{}: {} = '{}' is not a number", file.string(), key, text));
    return static_cast<int>(*value);
}

}  // namespace

std::string shellQuote(const std::string& s) {
    std::string quoted = "'";
    for (char ch : s) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return quoted + "'";
}

std::string batchScript(const BatchPlan& plan) {
    if (plan.cases.empty()) throw std::logic_error("batchScript: no cases");
    std::string script = "#!/bin/bash\n";
    script += "# Written by `collapse run --engine slurm`: array task i runs case i.\n";
    script += sbatchLines(plan);
    script += "set -u\n";
    for (const auto& line : plan.settings.setup) script += line + "\n";
    script += caseArray(plan);
    script += "cd \"${cases[$SLURM_ARRAY_TASK_ID]}\" || exit 1\n";
    return script + taskBody(plan);
}

std::string parseJobId(const std::string& sbatchOutput) {
    std::istringstream is(sbatchOutput);
    for (std::string line; std::getline(is, line);) {
        const std::string id = line.substr(0, line.find(';'));
        if (!id.empty() && std::all_of(id.begin(), id.end(), [](unsigned char ch) {
                return std::isdigit(ch);
            })) {
            return id;
        }
    }
    throw Failure("sbatch gave no job id:\n" + sbatchOutput);
}

std::map<std::string, std::string> parseSqueue(const std::string& text) {
    std::map<std::string, std::string> states;
    std::istringstream is(text);
    for (std::string line; std::getline(is, line);) {
        const auto bar = line.find('|');
        if (bar == std::string::npos) continue;
        states[line.substr(0, bar)] = line.substr(bar + 1);
    }
    return states;
}

RunStatus queuedRunStatus(const std::string& slurmState) {
    static const std::set<std::string> waiting{"PENDING", "CONFIGURING", "REQUEUED",
                                               "REQUEUE_HOLD", "REQUEUE_FED", "RESV_DEL_HOLD"};
    return waiting.count(slurmState) ? RunStatus::Pending : RunStatus::Running;
}

std::optional<TaskResult> readTaskResult(const fs::path& caseDir) {
    const fs::path file = caseDir / kTaskResult;
    if (!fs::exists(file)) return std::nullopt;
    auto values = readKeyValueFile(file);
    TaskResult result;
    result.exitCode = parseInt(values["exit_code"], file, "exit_code");
    result.wallSeconds = parseInt(values["wall_seconds"], file, "wall_seconds");
    result.step = values["step"];
    return result;
}

std::string failureReason(const TaskResult& result) {
    if (result.step == "stopped") {
        return "stopped by SLURM (time limit or scancel); --retry-failed resumes it from its "
               "last written time";
    }
    return fmt::format("{} exited with status {}", result.step, result.exitCode);
}

}  // namespace gc
