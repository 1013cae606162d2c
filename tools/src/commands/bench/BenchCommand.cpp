// `collapse bench`: run on purpose, never as a timed test. Prints cells,
// steps, mean and minimum time step, wall seconds per simulated second and
// cell-steps per second per core of this solver and of twoPhaseEulerFoam
// on the same case, and their ratio; writes the table to <out>/bench.txt.
// With --to-solution, this solver's time to solution of the long cases
// instead (studies/TimeToSolution.hpp), to <out>/to-solution.txt.
#include "commands/bench/BenchCommand.hpp"

#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "common/Table.hpp"
#include "run/Engine.hpp"
#include "studies/Benchmark.hpp"
#include "studies/TimeToSolution.hpp"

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

// The user's --set overrides, then the bench's own keys (which they do not
// override: --cell-size and the times are the bench's options)
std::vector<std::string> withOverrides(std::vector<std::string> overrides, const std::vector<std::string>& own) {
    overrides.insert(overrides.end(), own.begin(), own.end());
    return overrides;
}

// --to-solution: Case 2 and Case 3 to their long times on one grid.
int timeToSolution(const po::variables_map& vm, const std::vector<std::string>& overrides, const std::string& out,
                   Context& ctx) {
    const auto ranks = parseRanks(vm.count("ranks") && !vm["ranks"].defaulted() ? vm["ranks"].as<std::string>() : "2");
    if (ranks.size() != 1) throw InputError("--to-solution: --ranks takes one rank count, e.g. 2");
    const double cellSize = vm["cell-size"].defaulted() ? 0.001 : vm["cell-size"].as<double>();
    const double looseTime = vm["loose-time"].as<double>(), denseTime = vm["dense-time"].as<double>();
    requireInRange(looseTime > 0, "--loose-time", looseTime, "> 0");
    requireInRange(denseTime > 0, "--dense-time", denseTime, "> 0");
    SolutionPlan plan;
    for (const auto& [file, t] : {std::pair{"case2-loose.ini", looseTime}, std::pair{"case3-dense.ini", denseTime}}) {
        CaseSpec spec = readCaseSpec(fs::path(GC_CASES_DEFAULT) / file,
                                     withOverrides(overrides, {fmt::format("mesh.cell_size={:.17g}", cellSize),
                                                               fmt::format("time.end={:.17g}", t)}));
        plan.runs.push_back({spec.name, spec});
    }
    plan.ranks = ranks.front();
    plan.sideBySide = vm.count("side-by-side") > 0;
    plan.workDir = out;
    plan.solver = RunOptions::defaultSolver();
    fs::create_directories(plan.workDir);

    InterruptGuard guard;
    const auto results = runTimeToSolution(plan, ctx.out, InterruptGuard::requested());
    if (InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);
    const std::string table = timeToSolutionTable(results, plan.sideBySide);
    writeFileAtomically(plan.workDir / "to-solution.txt", table);
    fmt::print(ctx.out, "\n{}", table);
    for (const auto& r : results) {
        if (!r.failure.empty()) throw Failure(fmt::format("{} failed: {}", r.name, r.failure));
    }
    return 0;
}

}  // namespace

int bench(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse bench [--spec FILE] [--cell-size M] [--time S] [--ranks 1,2] [--out DIR] [--set key=value]...\n"
        "       collapse bench --to-solution [--cell-size M] [--ranks R] [--side-by-side] "
        "[--loose-time S] [--dense-time S] [--out DIR] [--set key=value]...";
    std::vector<std::string> overrides;
    std::string spec = std::string(GC_CASES_DEFAULT) + "/case2-loose.ini", out = "bench", ranks = "1,2";
    double cellSize = 0.002, time = 0.2, looseTime = 4, denseTime = 12;
    po::options_description desc("options");
    desc.add_options()
        ("spec", po::value(&spec)->default_value(spec), "case spec (default: Case 2, loose)")
        ("cell-size", po::value(&cellSize)->default_value(cellSize, "0.002"),
         "grid [m] (with --to-solution: default 0.001, the paper's)")
        ("time", po::value(&time)->default_value(time, "0.2"), "physical time each solver runs [s]")
        ("ranks", po::value(&ranks)->default_value(ranks),
         "rank counts to run, comma-separated (with --to-solution: one, default 2)")
        ("out", po::value(&out)->default_value(out), "work folder (cases are made fresh each time)")
        ("to-solution", "instead: this solver's time to solution of Case 2 and Case 3 (run on purpose)")
        ("loose-time", po::value(&looseTime)->default_value(looseTime, "4"), "--to-solution: Case 2's end [s]")
        ("dense-time", po::value(&denseTime)->default_value(denseTime, "12"), "--to-solution: Case 3's end [s]")
        ("side-by-side", "--to-solution: both cases at once, each on --ranks ranks")
        ("set", po::value(&overrides)->composing(),
         "override a spec value of every case run: key=value (repeatable; not the grid or the end time)");
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    if (vm->count("to-solution")) return timeToSolution(*vm, overrides, out, ctx);
    requireInRange(time > 0, "--time", time, "> 0");

    BenchPlan plan;
    plan.spec = readCaseSpec(spec, withOverrides(overrides, {fmt::format("mesh.cell_size={:.17g}", cellSize),
                                                             fmt::format("time.end={:.17g}", time),
                                                             fmt::format("time.write_interval={:.17g}", time)}));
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
