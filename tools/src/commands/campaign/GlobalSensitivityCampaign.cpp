// `collapse campaign morris` and `collapse campaign sobol`: the parameters
// of the paper's Table 3 or 4 varied together over their spans (global
// sensitivity), through the same engines as every campaign. Morris screens
// all of them at (k + 1) r runs; Sobol apportions the variance of H and L
// among a few at N (k + 2) runs, with bootstrap intervals.
#include "commands/campaign/CampaignCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Interrupt.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "run/Runner.hpp"
#include "studies/GlobalFactors.hpp"
#include "studies/MorrisScreening.hpp"
#include "studies/Sensitivity.hpp"
#include "studies/SobolIndices.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace gc::cli {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kResponses{"H(c=0.5)", "L(c=0.5)", "L(c=0.1)"};

struct GlobalOptions {
    std::string out, packing;
    std::vector<std::string> parameters, overrides;
    double cellSize = 0.002;
    double time = 0;  // 0: the table's
    unsigned seed = 1;
    CampaignOptions common;
};

void addGlobalOptions(po::options_description& desc, GlobalOptions& o) {
    desc.add_options()
        ("out", po::value(&o.out)->required(), "campaign folder; a rerun resumes it")
        ("packing", po::value(&o.packing)->required(), "loose (Table 3, t = 0.66 s) or dense (Table 4, t = 9 s)")
        ("cell-size", po::value(&o.cellSize)->default_value(o.cellSize, "0.002"), "grid [m]")
        ("parameters", po::value(&o.parameters)->multitoken(),
         "the factors (default: every parameter the table varies), e.g. b K chi c_c eta_2")
        ("time", po::value(&o.time), "report time [s] (default: the table's)")
        ("set", po::value(&o.overrides)->composing(), "override a spec value in every run (repeatable)")
        ("seed", po::value(&o.seed)->default_value(o.seed), "of the sample plan");
    addCampaignOptions(desc, o.common);
}

std::vector<PaperValue> paperValues(const GlobalOptions& o) {
    return loadPaperValues(fs::path(o.common.referenceData) / "lee-huang-paper.csv");
}

// --parameters of the packing's table (all when none given)
std::vector<Factor> chosenFactors(const GlobalOptions& o, const std::vector<PaperValue>& paper) {
    return keepFactors(tableFactors(paper, o.packing), o.parameters);
}

// The paper's one-at-a-time spread of L for each factor (Table 3 or 4)
std::vector<double> paperSpreads(const GlobalOptions& o, const std::vector<PaperValue>& paper,
                                 const std::vector<Factor>& factors) {
    std::vector<double> spreads;
    for (const auto& f : factors) spreads.push_back(paperRange(paper, o.packing, f.name));
    return spreads;
}

double reportTime(const GlobalOptions& o) { return o.time > 0 ? o.time : packingCase(o.packing).time; }

// The run folder of each of `count` points: <out>/runs/<name><n>.
std::vector<fs::path> pointRuns(const GlobalOptions& o, const std::string& name, std::size_t count) {
    std::vector<fs::path> runs;
    for (std::size_t n = 0; n < count; ++n) runs.push_back(fs::path(o.out) / "runs" / fmt::format("{}{:04d}", name, n));
    return runs;
}

// The responses at each point (NaN where the run failed), after writing
// and running a case per point; the plan's points and their values go to
// <out>/<name>-samples.csv. Empty when interrupted (a rerun resumes).
std::vector<std::vector<double>> runPoints(const GlobalOptions& o, const std::vector<Factor>& factors,
                                           const std::vector<UnitPoint>& points, const std::string& name,
                                           const RunOptions& runOptions, RunSummary& summary, Context& ctx) {
    const PackingCase packed = packingCase(o.packing);
    const double t = reportTime(o);
    const std::vector<fs::path> runs = pointRuns(o, name, points.size());
    for (std::size_t n = 0; n < points.size(); ++n) {  // every spec is checked before any run starts
        auto overrides = o.overrides;
        const auto varied = factorOverrides(factors, points[n]);
        overrides.insert(overrides.end(), varied.begin(), varied.end());
        overrides.push_back(fmt::format("mesh.cell_size={:.17g}", o.cellSize));
        overrides.push_back(fmt::format("time.end={:g}", t));
        fs::create_directories(runs[n].parent_path());
        writeCase(readCaseSpec(fs::path(o.common.cases) / packed.spec, overrides), runs[n]);
    }
    InterruptGuard guard;
    summary = runCases(runs, runOptions, ctx.out, InterruptGuard::requested());
    if (summary.interrupted > 0 || InterruptGuard::requested()) return {};

    Table samples{{}, {}};
    for (const auto& f : factors) samples.columns.push_back(f.name == "tau_p" ? "tau_p_index" : f.name);
    for (const auto& r : kResponses) samples.columns.push_back(r);
    std::vector<std::vector<double>> values;
    for (std::size_t n = 0; n < points.size(); ++n) {
        values.push_back(finishedRunValues(runs[n], kResponses, t));
        std::vector<double> row;
        for (std::size_t i = 0; i < factors.size(); ++i) {
            const Factor& f = factors[i];
            const std::string v = factorValue(f, points[n][i]);
            const auto category = std::find(f.categories.begin(), f.categories.end(), v) - f.categories.begin();
            row.push_back(f.categories.empty() ? std::stod(v) : static_cast<double>(category));
        }
        for (const double v : values.back()) row.push_back(100 * v);
        samples.rows.push_back(row);
    }
    writeCsvFile(samples, fs::path(o.out) / (name + "-samples.csv"));
    return values;
}

std::string factorList(const std::vector<Factor>& factors) {
    std::string md = "| factor | range |\n|---|---|\n";
    for (const auto& f : factors) {
        md += f.categories.empty()
                  ? fmt::format("| {} | {:g} to {:g}{} |\n", f.name, f.lo, f.hi, f.logScale ? " (log)" : "")
                  : fmt::format("| {} | {} |\n", f.name, fmt::join(f.categories, ", "));
    }
    return md;
}

// One bar chart of `columns` (with error bars from the next two columns of
// each when `intervals`) over the factors
void barChart(const Table& t, const fs::path& dir, const std::string& name, const std::string& title,
              const std::vector<std::string>& factors, bool intervals) {
    writeCsvFile(t, dir / (name + ".csv"));
    std::string xtics;
    for (std::size_t i = 0; i < factors.size(); ++i) xtics += fmt::format("{}\"{}\" {}", i ? ", " : "", factors[i], i);
    std::string plot = "plot ";
    const std::size_t series = intervals ? (t.columns.size() - 1) / 3 : t.columns.size() - 1;
    for (std::size_t s = 0; s < series; ++s) {
        const std::size_t col = intervals ? 2 + 3 * s : 2 + s;
        plot += fmt::format("{}'{}.csv' every ::1 using ($1{:+.2f}):{}{} with {} title '{}'", s ? ", \\\n     " : "",
                            name, (s - 0.5 * (series - 1)) * 0.25, col,
                            intervals ? fmt::format(":{}:{}:(0.12)", col + 1, col + 2) : "",
                            intervals ? "boxerrorbars" : "boxes", t.columns[col - 1]);
    }
    renderGnuplot(dir, name,
                  gnuplotPreamble(name, title) +
                      fmt::format("set xtics ({}) rotate by -45 noenhanced\nset boxwidth 0.25\n"
                                  "set style fill solid 0.5\nset xrange [-0.7:{}]\n{}{}\n",
                                  xtics, factors.size() - 0.3,
                                  // indices live in [0, 1]; an estimate outside at few samples is in the table
                                  intervals ? "set yrange [-0.1:1.1]\n" : "", plot));
}

// The spread of the prediction: quantiles of each response over the A and B
// samples (independent draws over the spans), and a histogram of L
std::string predictionSpread(const std::vector<std::vector<double>>& values, std::size_t samples,
                             const fs::path& dir, const std::string& name) {
    std::string md = "\n## The spread of the prediction\n\nOver the " + std::to_string(2 * samples) +
                     " independent samples (A and B), in cm:\n\n| response | 5 % | 25 % | median | 75 % | 95 % |\n"
                     "|---|---|---|---|---|---|\n";
    Table histogram{{"L_cm"}, {}};
    for (std::size_t r = 0; r < kResponses.size(); ++r) {
        std::vector<double> v;
        for (std::size_t n = 0; n < 2 * samples; ++n) {
            if (std::isfinite(values[n][r])) v.push_back(100 * values[n][r]);
        }
        if (v.empty()) continue;
        std::sort(v.begin(), v.end());
        const auto q = [&](double p) { return v[static_cast<std::size_t>(std::round(p * (v.size() - 1)))]; };
        md += fmt::format("| {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", kResponses[r], q(0.05), q(0.25),
                          q(0.5), q(0.75), q(0.95));
        if (kResponses[r] == "L(c=0.5)") {
            for (const double x : v) histogram.rows.push_back({x});
        }
    }
    const std::string chart = name + "-L-histogram";
    writeCsvFile(histogram, dir / (chart + ".csv"));
    renderGnuplot(dir, chart,
                  gnuplotPreamble(chart, "L (c = 0.5) over the samples") +
                      fmt::format("set xlabel 'L [cm]'\nset ylabel 'samples'\nbin = 0.5\nset boxwidth bin\n"
                                  "set style fill solid 0.5\nunset key\nplot '{}.csv' every ::1 using "
                                  "(bin * floor($1 / bin) + bin / 2):(1.0) smooth frequency with boxes notitle\n",
                                  chart));
    return md + fmt::format("\n![L over the samples]({}.png)\n", chart);
}

std::vector<std::string> names(const std::vector<Factor>& factors) {
    std::vector<std::string> n;
    for (const auto& f : factors) n.push_back(f.name);
    return n;
}

}  // namespace

int morrisCampaign(const Args& args, Context& ctx) {
    const std::string usage = "collapse campaign morris --out DIR --packing loose|dense [--trajectories R] "
                              "[--parameters b K ...] [--cell-size M] [--jobs N]";
    GlobalOptions o;
    int trajectories = 4;
    po::options_description desc("options");
    desc.add_options()("trajectories", po::value(&trajectories)->default_value(trajectories),
                       "Morris trajectories r: (k + 1) r runs");
    addGlobalOptions(desc, o);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = o.common.engine.resolve(*vm);
    if (trajectories < 2) throw InputError(fmt::format("--trajectories = {}: allowed >= 2", trajectories));
    const auto paper = paperValues(o);
    const auto factors = chosenFactors(o, paper);
    const CaseLock folder = lockCampaignFolder(o.out);
    const MorrisPlan plan = morrisPlan(static_cast<int>(factors.size()), trajectories, 4, o.seed);
    std::vector<UnitPoint> points;
    for (const auto& t : plan.trajectories) points.insert(points.end(), t.begin(), t.end());
    RunSummary summary;
    const std::string runPrefix = "morris";  // runs/morris<n>
    const auto values = runPoints(o, factors, points, runPrefix, runOptions, summary, ctx);
    if (values.empty()) return static_cast<int>(ExitCode::Interrupted);

    const std::string name = "morris-" + o.packing;
    std::string md = fmt::format("# Morris screening, {} packing, t = {:g} s, cells of {:g} m\n\n"
                                 "{} trajectories of {} runs on a 4-level grid; elementary effects per unit "
                                 "of each factor's range, in cm.\n\n{}\n",
                                 o.packing, reportTime(o), o.cellSize, trajectories,
                                 factors.size() + 1, factorList(factors));
    Table chart{{"index"}, {}};
    std::vector<MorrisIndices> indices;
    for (std::size_t r = 0; r < kResponses.size(); ++r) {
        std::vector<std::vector<double>> response;
        for (std::size_t t = 0; t < plan.trajectories.size(); ++t) {
            response.emplace_back();
            for (std::size_t j = 0; j <= factors.size(); ++j) {
                response.back().push_back(100 * values[t * (factors.size() + 1) + j][r]);
            }
        }
        indices.push_back(morrisIndices(plan, response));
        chart.columns.push_back("mu* " + kResponses[r]);
    }
    const auto oneAtATime = paperSpreads(o, paper, factors);
    const auto rank = ranksOf(indices[1].muStar), paperRank = ranksOf(oneAtATime);
    md += "| factor | " + fmt::format("{}", fmt::join(kResponses, " mu* | ")) +
          " mu* | sigma L(c=0.5) | effects | rank | the paper's L range, one at a time | its rank |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < factors.size(); ++i) {
        md += fmt::format("| {} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {} | {} | {:.2f} | {} |\n", factors[i].name,
                          indices[0].muStar[i], indices[1].muStar[i], indices[2].muStar[i], indices[1].sigma[i],
                          indices[1].effects[i], rank[i], oneAtATime[i], paperRank[i]);
        chart.rows.push_back({static_cast<double>(i), indices[0].muStar[i], indices[1].muStar[i], indices[2].muStar[i]});
    }
    md += "\nmu*: the mean size of the elementary effects on the response over each factor's span, all "
          "factors moving (Campolongo et al. 2007); sigma large against mu*: the effect depends on the other "
          "factors (interaction) or is not linear. The paper's range is max - min of L over its base run and "
          "the rows that vary the factor alone (Table 3 or 4).\n";
    md += fmt::format("\n![mu* of each factor]({}.png)\n", name);
    barChart(chart, o.out, name, "Morris mu* [cm per range]", names(factors), false);
    publishCampaignPage(o.out, name, md, summary, pointRuns(o, runPrefix, points.size()), ctx);
    return 0;
}

int sobolCampaign(const Args& args, Context& ctx) {
    const std::string usage = "collapse campaign sobol --out DIR --packing loose|dense --parameters b K ... "
                              "[--samples N] [--cell-size M] [--jobs N]";
    GlobalOptions o;
    int samples = 32;
    po::options_description desc("options");
    desc.add_options()("samples", po::value(&samples)->default_value(samples), "base samples N: N (k + 2) runs");
    addGlobalOptions(desc, o);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = o.common.engine.resolve(*vm);
    if (samples < 4) throw InputError(fmt::format("--samples = {}: allowed >= 4", samples));
    const auto paper = paperValues(o);
    const auto factors = chosenFactors(o, paper);
    const CaseLock folder = lockCampaignFolder(o.out);
    const SaltelliPlan plan = saltelliPlan(static_cast<int>(factors.size()), samples, o.seed);
    RunSummary summary;
    const std::string runPrefix = "sobol";  // runs/sobol<n>
    const auto values = runPoints(o, factors, plan.points(), runPrefix, runOptions, summary, ctx);
    if (values.empty()) return static_cast<int>(ExitCode::Interrupted);

    const std::string name = "sobol-" + o.packing;
    std::string md = fmt::format("# Sobol indices, {} packing, t = {:g} s, cells of {:g} m\n\n"
                                 "{} base samples, {} runs; first-order S and total S_T with 95 % bootstrap "
                                 "intervals.\n\n{}\n",
                                 o.packing, reportTime(o), o.cellSize, samples,
                                 plan.points().size(), factorList(factors));
    std::vector<double> totalOfL;
    for (std::size_t r = 0; r < kResponses.size(); ++r) {
        std::vector<double> response;
        for (const auto& v : values) response.push_back(v[r]);
        const SobolIndices s = sobolIndices(plan, response, 1000, o.seed + 1);
        if (kResponses[r] == "L(c=0.5)") {
            for (const auto& t : s.total) totalOfL.push_back(t.estimate);
        }
        md += fmt::format("\n## {} ({} complete rows)\n\n| factor | S | S_T |\n|---|---|---|\n", kResponses[r], s.rows);
        Table chart{{"index", "S", "S_lo", "S_hi", "S_T", "S_T_lo", "S_T_hi"}, {}};
        for (std::size_t i = 0; i < factors.size(); ++i) {
            const auto &f = s.first[i], &t = s.total[i];
            md += fmt::format("| {} | {:.2f} ({:.2f} to {:.2f}) | {:.2f} ({:.2f} to {:.2f}) |\n", factors[i].name,
                              f.estimate, f.low, f.high, t.estimate, t.low, t.high);
            chart.rows.push_back({static_cast<double>(i), f.estimate, f.low, f.high, t.estimate, t.low, t.high});
        }
        const std::string chartName = fmt::format("{}-{}", name, variantSlug(kResponses[r]));
        barChart(chart, o.out, chartName, "Sobol indices of " + kResponses[r], names(factors), true);
        md += fmt::format("\n![Sobol indices of {}]({}.png)\n", kResponses[r], chartName);
    }
    const auto oneAtATime = paperSpreads(o, paper, factors);
    const auto rank = ranksOf(totalOfL), paperRank = ranksOf(oneAtATime);
    md += "\n## Beside the paper's one-at-a-time ranking\n\n| factor | rank by S_T of L(c=0.5) | the paper's L "
          "range, one at a time | its rank |\n|---|---|---|---|\n";
    for (std::size_t i = 0; i < factors.size(); ++i) {
        md += fmt::format("| {} | {} | {:.2f} | {} |\n", factors[i].name, rank[i], oneAtATime[i], paperRank[i]);
    }
    md += predictionSpread(values, plan.A.size(), o.out, name);
    publishCampaignPage(o.out, name, md, summary, pointRuns(o, runPrefix, plan.points().size()), ctx);
    return 0;
}

}  // namespace gc::cli
