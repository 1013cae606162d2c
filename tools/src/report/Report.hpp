// `collapse report`: Markdown and HTML with PNG figures (gnuplot) for runs:
// free surfaces against the experiment at each measured time (as the
// paper's Figs. 4, 5), fronts against time, c_max(t) (Fig. 8), the pore
// pressure extremes (Fig. 12) and at the bed probe at x = 2 cm, and the
// table of validation checks.
#pragma once

#include "report/FieldFigures.hpp"
#include "results/RunResults.hpp"
#include "validation/Experiments.hpp"
#include "validation/Validation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct ReportedRun {
    std::string name;       // section title and figure prefix
    std::string packing;    // loose or dense
    std::string setup;      // what was run (describeRun)
    RunResults results;
    std::vector<Check> checks;
    std::vector<FieldFigure> fieldFigures;  // their PNGs relative to the report's folder
    std::string animation;                  // its MP4, relative to the report's folder; empty: none
};

// One sentence saying what a run directory holds: grid and cells, tau_p
// model, turbulence model, end time, and the wall time of its last attempt
// once it has one. Reads its case-spec.ini and run-state.
std::string describeRun(const std::filesystem::path& runDir);

// The subset of Markdown these reports use (headings, tables, images,
// paragraphs) as a standalone HTML page.
std::string markdownToHtml(const std::string& markdown);

// Writes <outDir>/report.md, report.html and the figures (PNG, with their
// CSV data and gnuplot scripts) for every run.
void writeReport(const std::vector<ReportedRun>& runs,
                 const std::vector<MeasuredSeries>& experiments,
                 const std::filesystem::path& outDir);

}  // namespace gc
