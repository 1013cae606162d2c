#include "commands/run/RunCommand.hpp"

#include "cli/EngineOptions.hpp"
#include "cli/Interrupt.hpp"
#include "common/Errors.hpp"
#include "run/Runner.hpp"

#include <fmt/ostream.h>
#include <fmt/ranges.h>

namespace gc::cli {

int runCommand(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse run CASE_DIR... [--engine local|slurm] [--jobs N] [--ranks R] [--retry-failed] "
        "[--progress SECONDS] [SLURM options]";
    std::vector<std::string> cases;
    EngineOptions engine;
    po::options_description desc("options");
    desc.add_options()
        ("case", po::value(&cases)->required()->multitoken(), "case directories (from collapse generate)");
    engine.addTo(desc);
    po::positional_options_description positional;
    positional.add("case", -1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;
    const RunOptions options = engine.resolve(*vm);

    InterruptGuard guard;
    const auto summary =
        runCases({cases.begin(), cases.end()}, options, ctx.out, InterruptGuard::requested());
    fmt::print(ctx.out, "[collapse run] {} done, {} failed, {} interrupted{}{}, of {}\n", summary.done,
               summary.failed, summary.interrupted,
               summary.submitted ? fmt::format(", {} queued on SLURM", summary.submitted) : "",
               summary.busy ? fmt::format(", {} in use by another process", summary.busy) : "",
               cases.size());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);
    if (summary.failed > 0) {
        throw Failure(fmt::format("{} of {} runs failed:\n  {}", summary.failed, cases.size(),
                                  fmt::join(summary.failures, "\n  ")));
    }
    if (summary.busy > 0) {
        fmt::print(ctx.err, "collapse: {} of {} runs are in use by another process:\n  {}\n", summary.busy,
                   cases.size(), fmt::join(summary.busyCases, "\n  "));
        return static_cast<int>(ExitCode::Busy);
    }
    return 0;
}

}  // namespace gc::cli
