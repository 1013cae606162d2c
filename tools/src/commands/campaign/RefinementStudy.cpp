// The refined parameter's studies: `collapse campaign grid` and `collapse
// campaign timestep` (RefinementStudy.hpp).
#include "commands/campaign/RefinementStudy.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Interrupt.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "run/Engine.hpp"
#include "run/Runner.hpp"
#include "studies/GridConvergence.hpp"
#include "studies/Sensitivity.hpp"
#include "validation/PaperValues.hpp"

#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Quantity {
    std::string column;  // in collapseDiagnostics.dat
    std::string label;
    double scale;        // to the unit shown
    const char* format;
};

// The columns every level is compared on; H and L in cm, p_d in Pa, the
// grains shed by the column in % of all (the first three are the figure's).
std::vector<Quantity> studyQuantities(const CaseSpec& spec) {
    return {
        {"H(c=0.5)", "H (c = 0.5) [cm]", 100, "{:.3f}"},
        {"L(c=0.5)", "L (c = 0.5) [cm]", 100, "{:.3f}"},
        {"L(c=0.1)", "L (c = 0.1) [cm]", 100, "{:.3f}"},
        {"c_max", "c_max", 1, "{:.4f}"},
        {"pd_min", "p_d min [Pa]", 1, "{:.4g}"},
        {shedColumn(spec), fmt::format("shed beyond {:g} cm [%]", 100 * shedBoundary(spec)), 100, "{:.1f}"},
    };
}

struct LevelResult {
    double h;
    long count;                  // cells or steps
    std::vector<double> values;  // one per quantity, scaled; NaN when not done
};

std::string countLabel(const RefinementAxis& axis) {
    return axis.count == RefinementAxis::Count::Cells ? "cells" : "steps";
}

std::string shown(const Quantity& q, double v) {
    return std::isnan(v) ? "-" : fmt::format(fmt::runtime(q.format), v);
}

// The head of a table of two leading columns and one per quantity.
std::string quantitiesHead(const std::string& first, const std::string& second,
                           const std::vector<Quantity>& quantities) {
    std::string md = fmt::format("| {} | {} |", first, second);
    std::string rule = "|---|---|";
    for (const auto& q : quantities) {
        md += fmt::format(" {} |", q.label);
        rule += "---|";
    }
    return md + "\n" + rule + "\n";
}

// The rest of a row: each quantity's value as shown.
std::string quantitiesCells(const std::vector<Quantity>& quantities, const std::vector<double>& values) {
    std::string md;
    for (std::size_t k = 0; k < quantities.size(); ++k) md += " " + shown(quantities[k], values[k]) + " |";
    return md + "\n";
}

std::string runsTable(const RefinementAxis& axis, const std::vector<Quantity>& quantities,
                      const std::vector<LevelResult>& runs) {
    std::string md = quantitiesHead(fmt::format("{} [{}]", axis.symbol, axis.unit), countLabel(axis), quantities);
    for (const auto& r : runs) {
        md += fmt::format("| {:g} | {} |", axis.scale * r.h, r.count < 0 ? std::string("-") : std::to_string(r.count));
        md += quantitiesCells(quantities, r.values);
    }
    return md;
}

// One row per quantity: convergence, order, extrapolation, GCI of the finest level.
std::string estimatesTable(const RefinementAxis& axis, const std::vector<Quantity>& quantities,
                           const std::vector<LevelResult>& runs, std::vector<double>& extrapolated) {
    std::string md = fmt::format("| quantity | convergence | observed order | extrapolated | "
                                 "GCI of the finest {} |\n|---|---|---|---|---|\n", axis.symbol);
    for (std::size_t k = 0; k < quantities.size(); ++k) {
        std::vector<double> h, phi;
        for (const auto& r : runs) {
            if (!std::isnan(r.values[k])) {
                h.push_back(r.h);
                phi.push_back(r.values[k]);
            }
        }
        extrapolated.push_back(kNaN);
        if (h.size() < 3) {
            md += fmt::format("| {} | fewer than three levels with a value | - | - | - |\n", quantities[k].label);
            continue;
        }
        const GridEstimate e = gridEstimate(h, phi);
        if (e.convergence != Convergence::Monotone) {
            md += fmt::format("| {} | {} | - | - | - |\n", quantities[k].label, toString(e.convergence));
            continue;
        }
        if (!inAsymptoticRange(e)) {
            md += fmt::format("| {} | monotone | {:.2f} | - (order below {:g}: not asymptotic) | - |\n",
                              quantities[k].label, e.order, kLeastAsymptoticOrder);
            continue;
        }
        extrapolated.back() = e.extrapolated;
        md += fmt::format("| {} | monotone | {:.2f} | {} | {:.1f} % |\n", quantities[k].label, e.order,
                          shown(quantities[k], e.extrapolated), 100 * e.gciFine);
    }
    return md;
}

// H and both fronts against the refined parameter, the extrapolations drawn at zero.
void refinementFigure(const RefinementAxis& axis, const std::vector<LevelResult>& runs,
                      const std::vector<double>& extrapolated, const fs::path& dir) {
    const std::string& name = axis.name;
    Table t{{"h", "H", "L05", "L01"}, {}};
    t.rows.push_back({0, extrapolated[0], extrapolated[1], extrapolated[2]});
    for (const auto& r : runs) t.rows.push_back({axis.scale * r.h, r.values[0], r.values[1], r.values[2]});
    std::sort(t.rows.begin(), t.rows.end());
    writeCsvFile(t, dir / (name + ".csv"));
    renderGnuplot(dir, name,
                  gnuplotPreamble(name, "H and L at the report time against the " + axis.symbol) +
                      fmt::format("set xlabel '{0} [{1}]; at 0 the Richardson extrapolation of the three "
                                  "finest'\nset ylabel '[cm]'\nset xrange [-0.1:*]\n",
                                  axis.symbol, axis.unit) +
                      "set key autotitle columnhead\n" +
                      fmt::format("plot '{0}.csv' using 1:3 with linespoints pt 7 title 'L (c = 0.5)', \\\n"
                                  "     '{0}.csv' using 1:4 with linespoints pt 5 title 'L (c = 0.1)', \\\n"
                                  "     '{0}.csv' using 1:2 with linespoints pt 9 title 'H (c = 0.5)'\n",
                                  name));
}

// The finest level again, its pore-pressure solves 10^k times tighter.
std::vector<RefinementLevel> replicateLevels(const RefinementLevel& finest, int replicates) {
    std::vector<RefinementLevel> out;
    for (int k = 1; k <= replicates; ++k) {
        RefinementLevel r = finest;
        r.spec.time.pressureTolerance = finest.spec.time.pressureTolerance / std::pow(10.0, k);
        r.slug = fmt::format("{}-replicate-{}", finest.slug, k);
        out.push_back(std::move(r));
    }
    return out;
}

// How the change between the two finest levels compares with the spread
// of the finest level's replicates: a change within it is not a measured
// refinement effect.
std::string againstScatter(double change, double spread) {
    if (std::isnan(spread) || std::isnan(change)) return "-";
    if (spread == 0) return "no scatter: the replicates agree";
    return change > spread ? fmt::format("{:.2g} times the scatter", change / spread)
                           : fmt::format("within the scatter ({:.2g} of it)", change / spread);
}

// The finest level and its replicates side by side, then, per quantity,
// the change between the two finest levels against their spread.
std::string scatterSection(const RefinementAxis& axis, const std::vector<Quantity>& quantities,
                           const std::vector<LevelResult>& runs, const RefinementLevel& finest,
                           const std::vector<RefinementLevel>& replicas,
                           const std::vector<std::vector<double>>& replicaValues) {
    if (replicas.empty()) {
        return "\nNo replicates (`--replicates N`): the run-to-run scatter of the finest level is not "
               "measured.\n";
    }
    std::string md = fmt::format("\n## Run-to-run scatter at the finest {}\n\n"
                                 "The finest level again with its pore-pressure solves 10, 100, ... times "
                                 "tighter: a perturbation far below the {}'s own error, so that what moves is "
                                 "round-off the flow amplifies.\n\n",
                                 axis.symbol, axis.symbol) +
                     quantitiesHead("run", "pressure tolerance", quantities);
    std::vector<std::vector<double>> byQuantity(quantities.size());
    auto row = [&](const RefinementLevel& level, const std::vector<double>& values) {
        md += fmt::format("| {} | {:g} |", level.slug, level.spec.time.pressureTolerance) +
              quantitiesCells(quantities, values);
        for (std::size_t k = 0; k < quantities.size(); ++k) byQuantity[k].push_back(values[k]);
    };
    row(finest, runs.front().values);
    for (std::size_t i = 0; i < replicas.size(); ++i) row(replicas[i], replicaValues[i]);
    md += "\n| quantity | change between the two finest levels | scatter of the finest | the change against "
          "the scatter |\n|---|---|---|---|\n";
    for (std::size_t k = 0; k < quantities.size(); ++k) {
        const double spread = replicateSpread(byQuantity[k]);
        const double change = runs.size() > 1 ? std::abs(runs[0].values[k] - runs[1].values[k]) : kNaN;
        md += fmt::format("| {} | {} | {} | {} |\n", quantities[k].label, shown(quantities[k], change),
                          shown(quantities[k], spread), againstScatter(change, spread));
    }
    return md;
}

// Time steps a run has taken, over all its attempts (the log is appended to).
long stepsTaken(const fs::path& run) {
    std::ifstream is(run / kSolverLog);
    long steps = 0;
    for (std::string line; std::getline(is, line);) steps += line.rfind("Time = ", 0) == 0;
    return steps;
}

}  // namespace

std::string paperLine(const fs::path& referenceData, const std::string& packing, double t) {
    const auto paper = loadPaperValues(referenceData / "lee-huang-paper.csv");
    const auto H = paperBaseValue(paper, packing, "H", t), L = paperBaseValue(paper, packing, "L", t);
    return fmt::format("The paper's base case (1 mm cells): H {} cm, L {} cm.\n",
                       H ? fmt::format("{:.2f}", 100 * *H) : "-", L ? fmt::format("{:.2f}", 100 * *L) : "-");
}


void addReplicatesOption(po::options_description& desc, int& replicates) {
    desc.add_options()("replicates", po::value(&replicates)->default_value(0),
                       "run the finest level N more times, its pressure solves 10^k times tighter, to "
                       "measure the run-to-run scatter");
}

std::vector<double> sortedDistinct(std::vector<double> levels, const std::string& option,
                                   const std::string& level) {
    std::sort(levels.begin(), levels.end());
    if (std::adjacent_find(levels.begin(), levels.end()) != levels.end()) {
        throw InputError(fmt::format("--{}: every {} must be different", option, level));
    }
    return levels;
}

int runRefinementStudy(const RefinementAxis& axis, const std::vector<RefinementLevel>& levels,
                       int replicates, double reportTime, const fs::path& out, const RunOptions& runOptions,
                       const std::string& heading, const std::string& notes, Context& ctx) {
    if (replicates < 0) throw InputError(fmt::format("--replicates {}: must be 0 or more", replicates));
    const CaseLock folder = lockCampaignFolder(out);
    const std::vector<RefinementLevel> replicas = replicateLevels(levels.front(), replicates);
    std::vector<fs::path> dirs;
    for (const auto* group : {&levels, &replicas}) {
        for (const auto& level : *group) {
            dirs.push_back(out / "runs" / level.slug);
            fs::create_directories(dirs.back().parent_path());
            writeCase(level.spec, dirs.back());
        }
    }
    InterruptGuard guard;
    const RunSummary summary = runCases(dirs, runOptions, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);

    const std::vector<Quantity> quantities = studyQuantities(levels.front().spec);
    std::vector<std::string> columns;
    for (const auto& q : quantities) columns.push_back(q.column);
    auto valuesOf = [&](const fs::path& dir) {
        auto values = finishedRunValues(dir, columns, reportTime);
        for (std::size_t k = 0; k < values.size(); ++k) values[k] *= quantities[k].scale;
        return values;
    };
    std::vector<LevelResult> runs;
    for (std::size_t i = 0; i < levels.size(); ++i) {
        auto values = valuesOf(dirs[i]);
        const long count = axis.count == RefinementAxis::Count::Cells
                               ? long(levels[i].spec.cellsX()) * levels[i].spec.cellsY()
                               : (std::isnan(values.front()) ? -1 : stepsTaken(dirs[i]));
        runs.push_back({levels[i].h, count, std::move(values)});
    }
    std::vector<std::vector<double>> replicaValues;
    for (std::size_t i = levels.size(); i < dirs.size(); ++i) replicaValues.push_back(valuesOf(dirs[i]));
    std::vector<double> extrapolated;
    std::string md = heading + "\n\n" + runsTable(axis, quantities, runs) + "\n" +
                     estimatesTable(axis, quantities, runs, extrapolated) + "\n" + notes +
                     "\nThe estimate uses the three finest finished levels (Celik et al. 2008, J. Fluids "
                     "Eng. 130, 078001); GCI is 1.25 times the relative change to the finest level over "
                     "(r^p - 1).\n" +
                     scatterSection(axis, quantities, runs, levels.front(), replicas, replicaValues) +
                     fmt::format("\n![H and L against the {}]({}.png)\n", axis.symbol, axis.name);
    refinementFigure(axis, runs, extrapolated, out);
    publishCampaignPage(out, axis.name, md, summary, dirs, ctx);
    return 0;
}

}  // namespace gc::cli
