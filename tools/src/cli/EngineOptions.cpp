#include "cli/EngineOptions.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>

namespace gc::cli {

void EngineOptions::addTo(po::options_description& desc) {
    auto& o = options_;
    po::options_description common("running");
    common.add_options()
        ("engine", po::value(&engine_)->default_value(engine_), "local (this machine) or slurm (one job array on a cluster)")
        ("jobs,j", po::value(&o.jobs)->default_value(o.jobs), "runs at a time (local default: the cores here; slurm default: no limit)")
        ("ranks", po::value(&o.ranks)->default_value(o.ranks), "MPI ranks per run (decomposePar, then mpirun or srun)")
        ("retry-failed", po::bool_switch(&o.retryFailed), "run again the cases that failed before")
        ("progress", po::value(&o.progressSeconds)->default_value(o.progressSeconds), "seconds between progress lines");
    po::options_description slurm("slurm engine");
    auto& s = o.slurm;
    slurm.add_options()
        ("partition", po::value(&s.partition), "sbatch --partition")
        ("account", po::value(&s.account), "sbatch --account")
        ("time-limit", po::value(&s.timeLimit), "sbatch --time of each run, e.g. 04:00:00")
        ("setup", po::value(&s.setup)->composing(), "shell line each run executes first, e.g. 'module load openfoam' (repeatable)")
        ("sbatch-arg", po::value(&s.sbatchArgs)->composing(), "further sbatch option, e.g. --qos=long (repeatable)")
        ("slurm-dir", po::value(&s.scriptDir), "batch scripts and task logs (default: slurm/ beside the first case)")
        ("no-wait", "submit and return; the same command again follows the jobs")
        ("poll", po::value(&s.pollSeconds)->default_value(s.pollSeconds), "seconds between squeue calls");
    desc.add(common).add(slurm);
}

RunOptions EngineOptions::resolve(const po::variables_map& vm) const {
    RunOptions o = options_;
    if (engine_ == "local") {
        o.engine = EngineKind::Local;
        requireInRange(o.jobs >= 1, "--jobs", o.jobs, ">= 1");
    } else if (engine_ == "slurm") {
        o.engine = EngineKind::Slurm;
        if (vm["jobs"].defaulted()) o.jobs = 0;
        requireInRange(o.jobs >= 0, "--jobs", o.jobs, ">= 0 (0: no limit)");
        requireInRange(o.slurm.pollSeconds > 0, "--poll", o.slurm.pollSeconds, "> 0");
        o.slurm.wait = vm.count("no-wait") == 0;
    } else {
        throw InputError(fmt::format("--engine = '{}' is not an engine: allowed local, slurm", engine_));
    }
    requireInRange(o.ranks >= 1, "--ranks", o.ranks, ">= 1");
    requireInRange(o.progressSeconds > 0, "--progress", o.progressSeconds, "> 0");
    return o;
}

}  // namespace gc::cli
