// `collapse campaign grid`: one of the paper's cases on several grids, the
// quantities of Tables 3 and 4 at their time on each, and how far the finest
// grid is from converged (observed order, Richardson extrapolation, GCI).
#include "commands/campaign/CampaignCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "run/Runner.hpp"
#include "studies/GridConvergence.hpp"
#include "studies/Sensitivity.hpp"
#include "validation/PaperValues.hpp"

#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

// The columns every grid is compared on; H and L in cm, p_d in Pa, the
// grains shed by the column in % of all (the first three are the figure's).
std::vector<Quantity> gridQuantities(const CaseSpec& spec) {
    return {
        {"H(c=0.5)", "H (c = 0.5) [cm]", 100, "{:.3f}"},
        {"L(c=0.5)", "L (c = 0.5) [cm]", 100, "{:.3f}"},
        {"L(c=0.1)", "L (c = 0.1) [cm]", 100, "{:.3f}"},
        {"c_max", "c_max", 1, "{:.4f}"},
        {"pd_min", "p_d min [Pa]", 1, "{:.4g}"},
        {shedColumn(spec), fmt::format("shed beyond {:g} cm [%]", 100 * shedBoundary(spec)), 100, "{:.1f}"},
    };
}

struct GridRun {
    double cellSize;
    int cells;
    std::vector<double> values;  // one per quantity, scaled; NaN when not done
};

std::string shown(const Quantity& q, double v) {
    return std::isnan(v) ? "-" : fmt::format(fmt::runtime(q.format), v);
}

std::string runsTable(const std::vector<Quantity>& quantities, const std::vector<GridRun>& runs) {
    std::string md = "| cell size [mm] | cells |";
    std::string rule = "|---|---|";
    for (const auto& q : quantities) {
        md += fmt::format(" {} |", q.label);
        rule += "---|";
    }
    md += "\n" + rule + "\n";
    for (const auto& r : runs) {
        md += fmt::format("| {:g} | {} |", 1000 * r.cellSize, r.cells);
        for (std::size_t k = 0; k < quantities.size(); ++k) md += " " + shown(quantities[k], r.values[k]) + " |";
        md += "\n";
    }
    return md;
}

// One row per quantity: convergence, order, extrapolation, GCI of the finest grid.
std::string estimatesTable(const std::vector<Quantity>& quantities, const std::vector<GridRun>& runs,
                           std::vector<double>& extrapolated) {
    std::string md = "| quantity | convergence | observed order | extrapolated | GCI of the finest grid |\n"
                     "|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < quantities.size(); ++k) {
        std::vector<double> h, phi;
        for (const auto& r : runs) {
            if (!std::isnan(r.values[k])) {
                h.push_back(r.cellSize);
                phi.push_back(r.values[k]);
            }
        }
        extrapolated.push_back(kNaN);
        if (h.size() < 3) {
            md += fmt::format("| {} | fewer than three grids with a value | - | - | - |\n", quantities[k].label);
            continue;
        }
        const GridEstimate e = gridEstimate(h, phi);
        if (e.convergence != Convergence::Monotone) {
            md += fmt::format("| {} | {} | - | - | - |\n", quantities[k].label, toString(e.convergence));
            continue;
        }
        extrapolated.back() = e.extrapolated;
        md += fmt::format("| {} | monotone | {:.2f} | {} | {:.1f} % |\n", quantities[k].label, e.order,
                          shown(quantities[k], e.extrapolated), 100 * e.gciFine);
    }
    return md;
}

// H and both fronts against the cell size, the extrapolations drawn at zero.
void gridFigure(const std::vector<GridRun>& runs, const std::vector<double>& extrapolated,
                const fs::path& dir, const std::string& name) {
    Table t{{"cell_mm", "H", "L05", "L01"}, {}};
    t.rows.push_back({0, extrapolated[0], extrapolated[1], extrapolated[2]});
    for (const auto& r : runs) t.rows.push_back({1000 * r.cellSize, r.values[0], r.values[1], r.values[2]});
    std::sort(t.rows.begin(), t.rows.end());
    writeCsvFile(t, dir / (name + ".csv"));
    renderGnuplot(dir, name,
                  gnuplotPreamble(name + ".png", "H and L at the report time against the cell size") +
                      "set xlabel 'cell size [mm]; at 0 the Richardson extrapolation of the three finest grids'\nset ylabel '[cm]'\nset xrange [-0.1:*]\n"
                      "set key autotitle columnhead\n" +
                      fmt::format("plot '{0}.csv' using 1:3 with linespoints pt 7 title 'L (c = 0.5)', \\\n"
                                  "     '{0}.csv' using 1:4 with linespoints pt 5 title 'L (c = 0.1)', \\\n"
                                  "     '{0}.csv' using 1:2 with linespoints pt 9 title 'H (c = 0.5)'\n",
                                  name));
}

std::string paperLine(const fs::path& referenceData, const std::string& packing, double t) {
    const auto paper = loadPaperValues(referenceData / "lee-huang-paper.csv");
    const auto H = paperBaseValue(paper, packing, "H", t), L = paperBaseValue(paper, packing, "L", t);
    return fmt::format("The paper's base case (1 mm cells): H {} cm, L {} cm.\n",
                       H ? fmt::format("{:.2f}", 100 * *H) : "-", L ? fmt::format("{:.2f}", 100 * *L) : "-");
}

}  // namespace

int gridCampaign(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse campaign grid --out DIR --packing loose|dense --cell-sizes M M M... "
        "[--set key=value]... [--jobs N]";
    std::string out, packing;
    std::vector<double> cellSizes;
    std::vector<std::string> overrides;
    CampaignOptions common;
    po::options_description desc("options");
    desc.add_options()
        ("out", po::value(&out)->required(), "campaign folder; a rerun resumes it")
        ("packing", po::value(&packing)->required(), "loose (Case 2, t = 0.66 s) or dense (Case 3, t = 9 s)")
        ("cell-sizes", po::value(&cellSizes)->multitoken()->required(),
         "grids [m], three or more for an estimate; each must divide the tank and the column")
        ("set", po::value(&overrides)->composing(),
         "override a spec value on every grid, e.g. geometry.tank_height=0.102 (repeatable)");
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = common.engine.resolve(*vm);

    const PackingCase packed = packingCase(packing);
    const fs::path specFile = fs::path(common.cases) / packed.spec;
    std::sort(cellSizes.begin(), cellSizes.end());
    if (std::adjacent_find(cellSizes.begin(), cellSizes.end()) != cellSizes.end()) {
        throw InputError("--cell-sizes: every grid must be different");
    }
    std::vector<CaseSpec> specs;
    for (double h : cellSizes) {  // every grid is checked before anything is written
        auto o = overrides;
        o.push_back(fmt::format("mesh.cell_size={:.17g}", h));
        o.push_back(fmt::format("time.end={:g}", packed.time));
        specs.push_back(readCaseSpec(specFile, o));
        requireWholeColumn(specs.back(), specFile.string());
    }
    std::vector<fs::path> dirs;
    for (const auto& spec : specs) {
        dirs.push_back(fs::path(out) / "runs" / variantSlug(fmt::format("cell_size={:g}", spec.cellSize)));
        fs::create_directories(dirs.back().parent_path());
        writeCase(spec, dirs.back());
    }
    InterruptGuard guard;
    const RunSummary summary = runCases(dirs, runOptions, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);

    const std::vector<Quantity> quantities = gridQuantities(specs.front());
    std::vector<std::string> columns;
    for (const auto& q : quantities) columns.push_back(q.column);
    std::vector<GridRun> runs;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        auto values = finishedRunValues(dirs[i], columns, packed.time);
        for (std::size_t k = 0; k < values.size(); ++k) values[k] *= quantities[k].scale;
        runs.push_back({specs[i].cellSize, specs[i].cellsX() * specs[i].cellsY(), std::move(values)});
    }
    const std::string name = "grid-" + packing;
    std::vector<double> extrapolated;
    std::string md = fmt::format("# Grid convergence, {} packing ({}), t = {:g} s\n\n", packing,
                                 packed.spec, packed.time);
    md += runsTable(quantities, runs) + "\n" + estimatesTable(quantities, runs, extrapolated) + "\n" +
          paperLine(common.referenceData, packing, packed.time) +
          "\nThe estimate uses the three finest finished grids (Celik et al. 2008, J. Fluids Eng. "
          "130, 078001); GCI is 1.25 times the relative change to the finest grid over "
          "(r^p - 1).\n" +
          fmt::format("\n![H and L against the cell size]({}.png)\n", name);
    gridFigure(runs, extrapolated, out, name);
    publishCampaignPage(out, name, md, summary, runs.size(), ctx);
    return 0;
}

}  // namespace gc::cli
