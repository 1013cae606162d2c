#include "report/Report.hpp"

#include "common/Gnuplot.hpp"
#include "common/Table.hpp"
#include "run/RunState.hpp"
#include "spec/CaseSpec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

// Curves of time series cross the whole plot (the dense front rises through
// any corner), so their legend goes under it, where it hides no data.
const std::string kKeyBelow = "set key below nobox noopaque Left reverse noenhanced\n";

struct Figure {
    std::string file;     // PNG name
    std::string caption;
};

Table seriesTable(const RunResults& r, const std::vector<std::string>& columns) {
    Table t{{"time"}, {}};
    for (const auto& c : columns) t.columns.push_back(c);
    std::vector<std::vector<Point>> series;
    for (const auto& c : columns) series.push_back(r.series(c));
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        std::vector<double> row{r.rows[i][0]};
        for (const auto& s : series) row.push_back(s[i].y);
        t.rows.push_back(std::move(row));
    }
    return t;
}

Table pointsTable(const std::vector<Point>& points, double scale) {
    Table t{{"x", "y"}, {}};
    for (const auto& p : points) t.rows.push_back({p.x * scale, p.y * scale});
    return t;
}

// One time-series figure of a run: which columns, how labelled.
struct SeriesPlot {
    std::vector<std::string> columns;
    std::string ylabel;     // gnuplot enhanced text
    std::string what;       // title and caption
    std::string slug;       // file name suffix
    bool logTime = false;   // for what changes over decades of time
};

Figure timeSeriesFigure(const fs::path& dir, const std::string& prefix, const RunResults& r,
                        const SeriesPlot& p) {
    const std::string base = prefix + "_" + p.slug;
    writeCsvFile(seriesTable(r, p.columns), dir / (base + ".csv"));
    std::string plot = "plot ";
    for (std::size_t i = 0; i < p.columns.size(); ++i) {
        plot += fmt::format("{}'{}.csv' every ::1 using 1:{} with lines lw 2 title '{}'",
                            i ? ", \\\n     " : "", base, i + 2, p.columns[i]);
    }
    renderGnuplot(dir, base,
                  gnuplotPreamble(base, prefix + ": " + p.what) +
                      (p.logTime ? "set logscale x\nset autoscale xfix\n" : "") +
                      fmt::format("set xlabel 't [s]'\nset ylabel '{}'\n{}", p.ylabel, kKeyBelow) +
                      plot + "\n");
    return {base + ".png", fmt::format("{} against time", p.what)};
}

Figure frontFigure(const fs::path& dir, const std::string& prefix, const RunResults& r,
                   const std::vector<MeasuredSeries>& experiments, const std::string& packing) {
    const std::string base = prefix + "_front";
    writeCsvFile(seriesTable(r, {"L(c=0.5)", "L(c=0.1)"}), dir / (base + ".csv"));
    std::string plot = fmt::format(
        "plot '{0}.csv' every ::1 using 1:($2*100) with lines lw 2 title 'L, c = 0.5', \\\n"
        "     '{0}.csv' every ::1 using 1:($3*100) with lines lw 2 dt 2 title 'L, c = 0.1'",
        base);
    for (const auto& m : experiments) {
        if (m.packing != packing || m.kind != MeasuredSeries::Kind::Front) continue;
        Table t{{"t", "x"}, {}};
        for (const auto& p : m.points) t.rows.push_back({p.x, p.y * 100});
        writeCsvFile(t, dir / (base + "_measured.csv"));
        plot += fmt::format(", \\\n     '{}_measured.csv' every ::1 using 1:2 with points pt 7 "
                            "title 'Rondon et al. (2011), visible front'",
                            base);
    }
    renderGnuplot(dir, base,
                  gnuplotPreamble(base, prefix + ": runout") +
                      "set xlabel 't [s]'\nset ylabel 'front position [cm]'\n" + kKeyBelow +
                      plot + "\n");
    return {base + ".png", "front positions against time: the run's contours and the experiment"};
}

std::vector<Figure> profileFigures(const fs::path& dir, const std::string& prefix, const RunResults& r,
                                   const std::vector<MeasuredSeries>& experiments,
                                   const std::string& packing) {
    std::vector<Figure> figures;
    for (const auto& m : profilesOf(experiments, packing)) {
        const auto* p05 = r.profileNear("0.5", m.time, 0.006);
        if (!p05) continue;
        const auto* p01 = r.profileNear("0.1", m.time, 0.006);
        const bool both = p01 && p01->size() == p05->size();
        const std::string base = fmt::format("{}_profile_{:g}s", prefix, m.time);
        Table t{{"x", "h_c0.5"}, {}};
        if (both) t.columns.push_back("h_c0.1");
        for (std::size_t i = 0; i < p05->size(); ++i) {
            t.rows.push_back({(*p05)[i].x * 100, (*p05)[i].h * 100});
            if (both) t.rows.back().push_back((*p01)[i].h * 100);
        }
        writeCsvFile(t, dir / (base + ".csv"));
        writeCsvFile(pointsTable(m.points, 100), dir / (base + "_measured.csv"));
        std::string plot = fmt::format("plot '{}.csv' every ::1 using 1:2 with lines lw 2 title 'c = 0.5'", base);
        if (both) plot += fmt::format(", \\\n     '{}.csv' every ::1 using 1:3 with lines lw 2 dt 2 title 'c = 0.1'", base);
        plot += fmt::format(", \\\n     '{}_measured.csv' every ::1 using 1:2 with points pt 7 title "
                            "'Rondon et al. (2011){}'\n", base, m.suspect ? " (suspect)" : "");
        renderGnuplot(
            dir, base,
            gnuplotPreamble(base, fmt::format("{}: t = {:g} s", prefix, m.time)) +
                "set xlabel 'x [cm]'\nset ylabel 'h [cm]'\nset yrange [0:*]\n" + plot);
        figures.push_back({base + ".png", fmt::format("free surface at t = {:g} s", m.time)});
    }
    return figures;
}

std::vector<Figure> runFigures(const fs::path& dir, const ReportedRun& run,
                               const std::vector<MeasuredSeries>& experiments) {
    std::vector<Figure> f = profileFigures(dir, run.name, run.results, experiments, run.packing);
    f.push_back(frontFigure(dir, run.name, run.results, experiments, run.packing));
    // The dense column dilates within its first second and relaxes over
    // the next ten (Fig. 8b, Fig. 12b): a log time axis shows both.
    const bool dense = run.packing == "dense";
    f.push_back(timeSeriesFigure(dir, run.name, run.results,
                                 {{"c_max"}, "c_{max} [-]", "maximum concentration", "c_max", dense}));
    f.push_back(timeSeriesFigure(dir, run.name, run.results,
                                 {{"pd_max", "pd_min"}, "p_f^d [Pa]", "pore pressure extremes",
                                  "pd_extremes", dense}));
    for (const auto& column : run.results.columns) {
        if (column.rfind("pd_bed(x=0.02", 0) == 0) {
            f.push_back(timeSeriesFigure(dir, run.name, run.results,
                                         {{column}, "p_f^d [Pa]", "bed pore pressure at x = 2 cm",
                                          "pd_bed_2cm"}));
        }
    }
    return f;
}

std::string checksMarkdown(const std::vector<Check>& checks) {
    std::string md = "| check | run | reference | error | tolerance | status |\n|---|---|---|---|---|---|\n";
    for (const auto& c : checks) {
        md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", c.name, formatValue(c, c.value),
                          formatValue(c, c.reference), formatError(c, c.error),
                          c.tolerance ? formatError(c, *c.tolerance) : "-", statusOf(c));
    }
    return md;
}

}  // namespace

std::string describeRun(const fs::path& runDir) {
    const CaseSpec spec = readCaseSpec(runDir / "case-spec.ini", {});
    std::string line = fmt::format(
        "{:g} mm grid ({}), tau_p model {} ({}), turbulence {}, to t = {:g} s",
        spec.cellSize * 1000, spec.gridDescription(),
        closures::toString(spec.responseTimeModel), closures::equationOf(spec.responseTimeModel),
        spec.turbulence.model, spec.time.end);
    const RunState state = readRunState(runDir);
    if (state.status == RunStatus::Done) {
        line += fmt::format("; {:.0f} s of wall time", state.wallSeconds);
    } else {
        line += fmt::format("; run state: {}", toString(state.status));
    }
    return line + ".";
}

std::string markdownToHtml(const std::string& md) {
    std::istringstream lines(md);
    std::string html =
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>granular-collapse report</title>\n"
        "<style>body{font-family:sans-serif;max-width:60em;margin:auto} table{border-collapse:collapse}"
        " td,th{border:1px solid #999;padding:2px 8px} img{max-width:100%}</style></head><body>\n";
    bool inTable = false;
    for (std::string line; std::getline(lines, line);) {
        const bool row = line.rfind("| ", 0) == 0;
        if (line.rfind("|---", 0) == 0) continue;
        if (inTable && !row) {
            html += "</table>\n";
            inTable = false;
        }
        if (line.rfind("# ", 0) == 0) {
            html += "<h1>" + line.substr(2) + "</h1>\n";
        } else if (line.rfind("## ", 0) == 0) {
            html += "<h2>" + line.substr(3) + "</h2>\n";
        } else if (row) {
            if (!inTable) html += "<table>\n";
            inTable = true;
            html += "<tr>";
            std::istringstream cells(line.substr(1));
            for (std::string c; std::getline(cells, c, '|');) {
                if (!c.empty()) html += "<td>" + c + "</td>";
            }
            html += "</tr>\n";
        } else if (line.rfind("![", 0) == 0) {
            const auto close = line.find("](");
            html += fmt::format("<figure><img src=\"{}\"><figcaption>{}</figcaption></figure>\n",
                                line.substr(close + 2, line.size() - close - 3), line.substr(2, close - 2));
        } else if (!line.empty()) {
            html += "<p>" + line + "</p>\n";
        }
    }
    if (inTable) html += "</table>\n";
    return html + "</body></html>\n";
}

void writeReport(const std::vector<ReportedRun>& runs,
                 const std::vector<MeasuredSeries>& experiments, const fs::path& outDir) {
    fs::create_directories(outDir);
    std::string md = "# granular-collapse validation report\n\n"
                     "Runs of granularTwoPhaseFoam against the values Lee & Huang report and the "
                     "digitized experiments of Rondon et al. (2011). Every number and figure below "
                     "comes from the runs.\n\n";
    for (const auto& run : runs) {
        md += fmt::format("## {} ({} packing)\n\n", run.name, run.packing);
        if (!run.setup.empty()) md += run.setup + "\n\n";
        md += checksMarkdown(run.checks) + "\n";
        for (const auto& f : runFigures(outDir, run, experiments)) {
            md += fmt::format("![{}]({})\n\n", f.caption, f.file);
        }
        if (!run.fieldFigures.empty()) {
            md += "Fields (as the paper's Figs. 4 and 5): the contours c = 0.1 and 0.5 over p_d, "
                  "the experiment's surface as symbols, at the written time nearest each measured one.\n\n";
        }
        for (const auto& f : run.fieldFigures) {
            md += fmt::format("![{}: p_d and the contours c = 0.1, 0.5 at t = {:g} s]({})\n\n", run.name, f.time,
                              f.png.string());
        }
        if (!run.animation.empty()) {
            md += fmt::format("The collapse as a video, one frame per written time: [{}]({})\n\n", run.animation,
                              run.animation);
        }
    }
    writeFileAtomically(outDir / "report.md", md);
    writeFileAtomically(outDir / "report.html", markdownToHtml(md));
}

}  // namespace gc
