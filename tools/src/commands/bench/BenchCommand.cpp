// `collapse bench`: run on purpose, never as a timed test. Prints cells,
// steps, mean and minimum time step, wall seconds per simulated second and
// cell-steps per second per core of this solver and of twoPhaseEulerFoam
// on the same case, and their ratio; writes the table to <out>/bench.txt.
#include "commands/bench/BenchCommand.hpp"

#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "common/Table.hpp"
#include "run/Engine.hpp"
#include "studies/Benchmark.hpp"

#include <fmt/ostream.h>

#include <sstream>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

std::vector<int> parseRanks(const std::string& list) {
    std::vector<int> ranks;
    std::istringstream is(list);
    for (std::string item; std::getline(is, item, ',');) {
        std::size_t used = 0;
        int value = 0;
        try {
            value = std::stoi(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || value < 1) {
            throw InputError(fmt::format("--ranks = '{}': allowed a comma-separated list of "
                                         "integers >= 1, e.g. 1,2",
                                         list));
        }
        ranks.push_back(value);
    }
    if (ranks.empty()) throw InputError("--ranks is empty: allowed e.g. 1,2");
    return ranks;
}

}  // namespace

int bench(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse bench [--spec FILE] [--cell-size M] [--time S] [--ranks 1,2] [--out DIR]";
    std::string spec = std::string(GC_CASES_DEFAULT) + "/case2-loose.ini", out = "bench", ranks = "1,2";
    double cellSize = 0.002, time = 0.2;
    po::options_description desc("options");
    desc.add_options()
        ("spec", po::value(&spec)->default_value(spec), "case spec (default: Case 2, loose)")
        ("cell-size", po::value(&cellSize)->default_value(cellSize, "0.002"), "grid [m]")
        ("time", po::value(&time)->default_value(time, "0.2"), "physical time each solver runs [s]")
        ("ranks", po::value(&ranks)->default_value(ranks), "rank counts to run, comma-separated")
        ("out", po::value(&out)->default_value(out), "work folder (cases are made fresh each time)");
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    requireInRange(time > 0, "--time", time, "> 0");

    BenchPlan plan;
    plan.spec = readCaseSpec(spec, {fmt::format("mesh.cell_size={:.17g}", cellSize),
                                    fmt::format("time.end={:.17g}", time),
                                    fmt::format("time.write_interval={:.17g}", time)});
    plan.ranks = parseRanks(ranks);
    plan.workDir = out;
    plan.solver = RunOptions::defaultSolver();
    fs::create_directories(plan.workDir);

    InterruptGuard guard;
    const auto results = runBenchmark(plan, ctx.out, InterruptGuard::requested());
    if (InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);
    const std::string table = benchTable(results);
    writeFileAtomically(plan.workDir / "bench.txt", table);
    fmt::print(ctx.out, "\n{}", table);
    for (const auto& r : results) {
        if (!r.failure.empty()) throw Failure(fmt::format("{} on {} ranks failed: {}", r.solver, r.ranks, r.failure));
    }
    return 0;
}

}  // namespace gc::cli
