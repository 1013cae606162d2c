#include "commands/run/Run.hpp"

#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "core/Errors.hpp"
#include "core/LocalEngine.hpp"

#include <fmt/ostream.h>
#include <fmt/ranges.h>


namespace gc::cli {

int runCommand(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse run CASE_DIR... [--jobs N] [--ranks R] [--retry-failed] [--progress SECONDS]";
    std::vector<std::string> cases;
    RunOptions options;
    po::options_description desc("options");
    desc.add_options()
        ("case", po::value(&cases)->required()->multitoken(), "case directories (from collapse generate)")
        ("jobs,j", po::value(&options.jobs)->default_value(options.jobs), "runs at a time (default: the cores of this machine)")
        ("ranks", po::value(&options.ranks)->default_value(options.ranks), "MPI ranks per run (decomposePar + mpirun)")
        ("retry-failed", "run again the cases that failed before")
        ("progress", po::value(&options.progressSeconds)->default_value(options.progressSeconds), "seconds between progress lines");
    po::positional_options_description positional;
    positional.add("case", -1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    options.retryFailed = vm->count("retry-failed") > 0;
    requireInRange(options.jobs >= 1, "--jobs", options.jobs, ">= 1");
    requireInRange(options.ranks >= 1, "--ranks", options.ranks, ">= 1");
    requireInRange(options.progressSeconds > 0, "--progress", options.progressSeconds, "> 0");

    InterruptGuard guard;
    const auto summary =
        runCases({cases.begin(), cases.end()}, options, ctx.out, InterruptGuard::requested());
    fmt::print(ctx.out, "[collapse run] {} done, {} failed, {} interrupted, of {}\n", summary.done,
               summary.failed, summary.interrupted, cases.size());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);
    if (summary.failed > 0) {
        throw Failure(fmt::format("{} of {} runs failed:\n  {}", summary.failed, cases.size(),
                                  fmt::join(summary.failures, "\n  ")));
    }
    return 0;
}

}  // namespace gc::cli
