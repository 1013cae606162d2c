// The SLURM engine's pieces that need no cluster: the batch script, the
// reading of sbatch's, squeue's and the tasks' answers, and the engine
// options of `collapse run`. The engine itself runs against a real SLURM
// in tests/system/slurm_engine_test.sh.
#include "app/Collapse.hpp"
#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"
#include "run/Slurm.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

gc::BatchPlan twoCasePlan() {
    gc::BatchPlan plan;
    plan.cases = {"/runs/base", "/runs/it's quoted"};
    plan.solver = "/opt/gc/bin/granularTwoPhaseFoam";
    plan.logDir = "/runs/slurm";
    return plan;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

int collapseExitCode(std::vector<std::string> args, std::string& err) {
    std::ostringstream out, errors;
    gc::cli::Context ctx{out, errors};
    const int code = gc::cli::run(args, ctx);
    err = errors.str();
    return code;
}

}  // namespace

TEST(Slurm, BatchScriptIsOneArrayTaskPerCase) {
    auto plan = twoCasePlan();
    const std::string script = gc::batchScript(plan);
    EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
    EXPECT_TRUE(contains(script, "#SBATCH --array=0-1\n")) << script;
    EXPECT_TRUE(contains(script, "#SBATCH --ntasks=1\n"));
    EXPECT_TRUE(contains(script, "#SBATCH --output=/runs/slurm/collapse-%A_%a.out\n"));
    EXPECT_TRUE(contains(script, "    '/runs/base'\n"));
    EXPECT_TRUE(contains(script, "step '/opt/gc/bin/granularTwoPhaseFoam'\n"));
    EXPECT_FALSE(contains(script, "--partition"));
    EXPECT_FALSE(contains(script, "srun"));
    EXPECT_FALSE(contains(script, "decomposePar"));
    // A run stopped on several ranks is gathered before it resumes serially
    EXPECT_LT(script.find("then step reconstructPar -newTimes; fi\n"),
              script.find("step '/opt/gc/bin/granularTwoPhaseFoam'\n"));
}

TEST(Slurm, BatchScriptCarriesTheClusterSettings) {
    auto plan = twoCasePlan();
    plan.ranks = 4;
    plan.throttle = 3;
    plan.settings.partition = "compute";
    plan.settings.account = "geo123";
    plan.settings.timeLimit = "04:00:00";
    plan.settings.setup = {"module load openfoam/v1912"};
    const std::string script = gc::batchScript(plan);
    EXPECT_TRUE(contains(script, "#SBATCH --array=0-1%3\n")) << script;
    EXPECT_TRUE(contains(script, "#SBATCH --ntasks=4\n"));
    EXPECT_TRUE(contains(script, "#SBATCH --partition=compute\n"));
    EXPECT_TRUE(contains(script, "#SBATCH --account=geo123\n"));
    EXPECT_TRUE(contains(script, "#SBATCH --time=04:00:00\n"));
    EXPECT_TRUE(contains(script, "if [ ! -d processor3 ] || [ -d processor4 ] ||")) << script;
    EXPECT_TRUE(contains(script, "step srun '/opt/gc/bin/granularTwoPhaseFoam' -parallel\n"));
    EXPECT_TRUE(contains(script, "-parallel\nif find processor0 -mindepth 1 -maxdepth 1 -type d ! -name 0 "
                                 "! -name constant ! -name '*.torn*' | grep -q .; then step reconstructPar "
                                 "-newTimes; fi\nfinish 0\n"))
        << script;
    // The set-up comes before anything that needs OpenFOAM.
    EXPECT_LT(script.find("module load openfoam/v1912"), script.find("blockMesh"));
}

TEST(Slurm, BatchScriptIsValidBash) {
    const fs::path file = fs::path(::testing::TempDir()) / "gc-batch.sh";
    gc::writeFileAtomically(file, gc::batchScript(twoCasePlan()));
    const auto r = gc::captureProcess({"bash", "-n", file.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

// Runs array task 0 of a plan for `ranks` on a case holding the given time
// directories, with blockMesh, srun and the OpenFOAM utilities replaced by
// stubs that log their names: which steps the task took, in order.
std::string stepsTaken(const std::string& name, int ranks, const std::vector<std::string>& timeDirs) {
    const fs::path dir = fs::path(::testing::TempDir()) / "gc-slurm-steps" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "bin");
    fs::create_directories(dir / "case/constant/polyMesh");
    gc::writeFileAtomically(dir / "case/constant/polyMesh/owner", "");
    for (const auto& t : timeDirs) fs::create_directories(dir / "case" / t);
    for (const std::string tool : {"reconstructPar", "decomposePar", "solver"}) {
        gc::writeFileAtomically(dir / "bin" / tool, "#!/bin/bash\necho " + tool + " >> steps\n");
        fs::permissions(dir / "bin" / tool, fs::perms::owner_all);
    }
    gc::writeFileAtomically(dir / "bin/srun", "#!/bin/bash\n\"$@\"\n");
    fs::permissions(dir / "bin/srun", fs::perms::owner_all);
    gc::BatchPlan plan;
    plan.cases = {dir / "case"};
    plan.ranks = ranks;
    plan.solver = (dir / "bin/solver").string();
    plan.logDir = dir;
    gc::writeFileAtomically(dir / "task.sh", gc::batchScript(plan));
    const auto r = gc::captureProcess({"env", "SLURM_ARRAY_TASK_ID=0", "PATH=" + (dir / "bin").string() + ":/usr/bin:/bin",
                                       "bash", (dir / "task.sh").string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(dir / "case/steps");
    std::string steps, line;
    while (std::getline(in, line)) steps += (steps.empty() ? "" : " ") + line;
    return steps;
}

TEST(Slurm, TaskResumesFromTheLatestTimeOnAnyRankCount) {
    EXPECT_EQ(stepsTaken("fresh", 2, {"0"}), "decomposePar solver");
    EXPECT_EQ(stepsTaken("fresh-serial", 1, {"0"}), "solver");
    // stopped on 2 ranks before its times were gathered
    const std::vector<std::string> stopped{"0", "processor0/0", "processor0/0.2", "processor1/0",
                                           "processor1/0.2"};
    EXPECT_EQ(stepsTaken("resumed", 2, stopped), "solver reconstructPar");
    EXPECT_EQ(stepsTaken("serially", 1, stopped), "reconstructPar solver");
    // a serial stint after the decomposition: decomposed again, from it
    EXPECT_EQ(stepsTaken("after-serial", 2, {"0", "0.2", "0.4", "processor0/0.2", "processor1/0.2"}),
              "decomposePar solver reconstructPar");
    // stopped on 3 ranks, resumed on 2: gathered, then decomposed again
    EXPECT_EQ(stepsTaken("fewer-ranks", 2, {"0", "processor0/1e-01", "processor1/1e-01", "processor2/1e-01"}),
              "reconstructPar decomposePar solver reconstructPar");
}

TEST(Slurm, ShellQuoteSurvivesBash) {
    const std::string tricky = "a b'c\"$HOME`x`";
    const auto r = gc::captureProcess({"bash", "-c", "printf %s " + gc::shellQuote(tricky)});
    EXPECT_EQ(r.output, tricky);
}

TEST(Slurm, JobIdFromSbatch) {
    EXPECT_EQ(gc::parseJobId("1234\n"), "1234");
    EXPECT_EQ(gc::parseJobId("sbatch: warning: something\n987;cluster2\n"), "987");
    EXPECT_THROW(gc::parseJobId("sbatch: error: Batch job submission failed\n"), gc::Failure);
}

TEST(Slurm, SqueueTasksAndTheirRunStates) {
    const auto tasks = gc::parseSqueue("12_0|RUNNING\n12_1|PENDING\n12_2|COMPLETING\n");
    ASSERT_EQ(tasks.size(), 3u);
    EXPECT_EQ(tasks.at("12_1"), "PENDING");
    EXPECT_EQ(gc::queuedRunStatus("PENDING"), gc::RunStatus::Pending);
    EXPECT_EQ(gc::queuedRunStatus("REQUEUED"), gc::RunStatus::Pending);
    EXPECT_EQ(gc::queuedRunStatus("RUNNING"), gc::RunStatus::Running);
    EXPECT_EQ(gc::queuedRunStatus("COMPLETING"), gc::RunStatus::Running);
    EXPECT_EQ(gc::queuedRunStatus("SUSPENDED"), gc::RunStatus::Running);
}

TEST(Slurm, TaskResultsAndWhyTheyFailed) {
    const fs::path dir = fs::path(::testing::TempDir()) / "gc-task-result";
    fs::create_directories(dir);
    fs::remove(dir / gc::kTaskResult);
    EXPECT_FALSE(gc::readTaskResult(dir));
    gc::writeFileAtomically(dir / gc::kTaskResult, "exit_code=1\nwall_seconds=42\nstep=blockMesh\n");
    auto result = gc::readTaskResult(dir);
    ASSERT_TRUE(result);
    EXPECT_EQ(result->exitCode, 1);
    EXPECT_EQ(result->wallSeconds, 42);
    EXPECT_EQ(gc::failureReason(*result), "blockMesh exited with status 1");
    result->step = "stopped";
    EXPECT_TRUE(contains(gc::failureReason(*result), "--retry-failed resumes it"));
    gc::writeFileAtomically(dir / gc::kTaskResult, "exit_code=x\n");
    EXPECT_THROW(gc::readTaskResult(dir), gc::Failure);
}

TEST(Slurm, EngineOptionsAreChecked) {
    std::string err;
    EXPECT_EQ(collapseExitCode({"run", "x", "--engine", "pbs"}, err),
              static_cast<int>(gc::ExitCode::InvalidInput));
    EXPECT_TRUE(contains(err, "--engine = 'pbs' is not an engine: allowed local, slurm")) << err;
    EXPECT_EQ(collapseExitCode({"run", "x", "--engine", "slurm", "--poll", "0"}, err),
              static_cast<int>(gc::ExitCode::InvalidInput));
    EXPECT_TRUE(contains(err, "--poll = 0 is out of range")) << err;
}

TEST(Slurm, EngineWithoutSlurmCommandsFailsClearly) {
    const fs::path dir = fs::path(::testing::TempDir()) / "gc-slurm-case";
    fs::create_directories(dir / "system");
    gc::writeFileAtomically(dir / "system/controlDict", "endTime 1;\n");
    const std::string path = std::getenv("PATH");
    ::setenv("PATH", "/nonexistent", 1);
    std::string err;
    const int code = collapseExitCode({"run", dir.string(), "--engine", "slurm"}, err);
    ::setenv("PATH", path.c_str(), 1);
    EXPECT_EQ(code, static_cast<int>(gc::ExitCode::Failure));
    EXPECT_TRUE(contains(err, "--engine slurm needs sbatch in PATH")) << err;
}
