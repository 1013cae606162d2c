// `collapse campaign sensitivity`: the paper's Table 3 (loose) or Table 4
// (dense) run by this solver: one run per varied value, the table of the
// paper's H and L beside ours, and a tornado chart ranking the parameters.
#include "commands/campaign/CampaignCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Interrupt.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "run/Runner.hpp"
#include "studies/Sensitivity.hpp"

#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Outcome {
    std::string variant;
    std::string parameter;
    double paperH = kNaN, paperL = kNaN, ourH = kNaN, ourL = kNaN;
};

double paperValue(const std::vector<PaperValue>& paper, const std::string& table,
                  const std::string& variant, const std::string& quantity) {
    for (const auto& v : paper) {
        if (v.source == table && v.variant == variant && v.quantity == quantity) return v.value / 100;
    }
    return kNaN;
}

std::string cm(double v) { return std::isnan(v) ? "-" : fmt::format("{:.2f}", 100 * v); }

std::string outcomeTable(const std::vector<Outcome>& outcomes, double t) {
    std::string md = fmt::format(
        "| variant | paper H | our H | paper L | our L |\n|---|---|---|---|---|\n", t);
    for (const auto& o : outcomes) {
        md += fmt::format("| {} | {} | {} | {} | {} |\n", o.variant, cm(o.paperH), cm(o.ourH),
                          cm(o.paperL), cm(o.ourL));
    }
    return md;
}

// Per parameter, the range of L over its variants and the base; sorted by our range.
void tornado(const std::vector<Outcome>& outcomes, const fs::path& dir, const std::string& name) {
    std::map<std::string, std::array<double, 4>> range;  // our lo, hi; paper lo, hi
    const Outcome& base = outcomes.front();
    for (const auto& o : outcomes) {
        if (o.parameter == "base") continue;
        auto& r = range.try_emplace(o.parameter, std::array<double, 4>{base.ourL, base.ourL, base.paperL, base.paperL}).first->second;
        if (!std::isnan(o.ourL)) r = {std::min(r[0], o.ourL), std::max(r[1], o.ourL), r[2], r[3]};
        if (!std::isnan(o.paperL)) r = {r[0], r[1], std::min(r[2], o.paperL), std::max(r[3], o.paperL)};
    }
    std::vector<std::pair<std::string, std::array<double, 4>>> sorted(range.begin(), range.end());
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
        return a.second[1] - a.second[0] < b.second[1] - b.second[0];
    });
    Table t{{"index", "our_lo", "our_hi", "paper_lo", "paper_hi"}, {}};
    std::string ytics;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const auto& r = sorted[i].second;
        t.rows.push_back({static_cast<double>(i), 100 * r[0], 100 * r[1], 100 * r[2], 100 * r[3]});
        ytics += fmt::format("{}\"{}\" {}", i ? ", " : "", sorted[i].first, i);
    }
    writeCsvFile(t, dir / (name + ".csv"));
    renderGnuplot(dir, name,
                  gnuplotPreamble(name, "L (c = 0.5) over each parameter's range") +
                      fmt::format("set ytics ({})\nset ytics noenhanced\nset xlabel 'L [cm]'\n"
                                  "set yrange [-1:{}]\nset style fill solid 0.5\n",
                                  ytics, sorted.size()) +
                      fmt::format("plot '{0}.csv' every ::1 using (($2+$3)/2):1:2:3:($1-0.35):($1):(0) "
                                  "with boxxyerror title 'this solver', \\\n"
                                  "     '{0}.csv' every ::1 using (($4+$5)/2):1:4:5:($1):($1+0.35) "
                                  "with boxxyerror title 'Lee and Huang'\n",
                                  name));
}

}  // namespace

int sensitivityCampaign(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse campaign sensitivity --out DIR --packing loose|dense [--cell-size M] "
        "[--parameters tau_p,b,...] [--jobs N]";
    std::string out, packing;
    std::vector<std::string> parameters;
    double cellSize = 0.005;
    CampaignOptions common;
    po::options_description desc("options");
    desc.add_options()
        ("out", po::value(&out)->required(), "campaign folder; a rerun resumes it")
        ("packing", po::value(&packing)->required(), "loose (Table 3, t = 0.66 s) or dense (Table 4, t = 9 s)")
        ("cell-size", po::value(&cellSize)->default_value(cellSize, "0.005"), "grid [m]")
        ("parameters", po::value(&parameters)->multitoken(), "only these rows of the table (e.g. tau_p), besides the base run");
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = common.engine.resolve(*vm);

    const auto paper = loadPaperValues(fs::path(common.referenceData) / "lee-huang-paper.csv");
    std::vector<std::string> skipped;
    std::vector<Variant> plan = keepParameters(sensitivityPlan(paper, packing, skipped), parameters);
    // The unrunnable rows are never among --parameters (it refuses them): a
    // selection leaves them out, so they are not "not run" either.
    if (!parameters.empty()) skipped.clear();
    plan.insert(plan.begin(), Variant{"base", "base", {}});
    const bool loose = packing == "loose";
    const PackingCase packed = packingCase(packing);
    const double t = packed.time;
    const CaseLock folder = lockCampaignFolder(out);
    std::vector<fs::path> runs;
    for (const auto& v : plan) {  // every spec is checked before any run starts
        auto overrides = v.overrides;
        overrides.push_back(fmt::format("mesh.cell_size={:.17g}", cellSize));
        overrides.push_back(fmt::format("time.end={:g}", t));
        runs.push_back(fs::path(out) / "runs" / variantSlug(v.name));
        fs::create_directories(runs.back().parent_path());
        writeCase(readCaseSpec(fs::path(common.cases) / packed.spec, overrides), runs.back());
    }
    InterruptGuard guard;
    const RunSummary summary = runCases(runs, runOptions, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return static_cast<int>(ExitCode::Interrupted);

    const std::string& table = packed.table;
    std::vector<Outcome> outcomes;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        const auto ours = finishedRunValues(runs[i], {"H(c=0.5)", "L(c=0.5)"}, t);
        outcomes.push_back({plan[i].name, plan[i].parameter, paperValue(paper, table, plan[i].name, "H"),
                            paperValue(paper, table, plan[i].name, "L"), ours[0], ours[1]});
    }
    const std::string name = "sensitivity-" + packing;
    std::string md = fmt::format("# Sensitivity, {} packing ({} of the paper), t = {:g} s, cells of {:g} m\n\n"
                                 "H and L of the c = 0.5 contour [cm].\n\n",
                                 packing, loose ? "Table 3" : "Table 4", t, cellSize);
    md += outcomeTable(outcomes, t);
    if (!skipped.empty()) md += "\nNot run:\n\n- " + fmt::format("{}", fmt::join(skipped, "\n- ")) + "\n";
    md += fmt::format("\n![L over each parameter's range]({}.png)\n", name);
    tornado(outcomes, out, name);
    publishCampaignPage(out, name, md, summary, runs, ctx);
    return 0;
}

}  // namespace gc::cli
