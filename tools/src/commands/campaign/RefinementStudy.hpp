// What the grid and the time-step campaigns share: one case run at a
// sequence of refinements of one numerical parameter (the cell size, the
// time step), the quantities of Tables 3 and 4 at the report time for
// each, and how far the finest is from converged: observed order,
// Richardson extrapolation and the convergence index of the finest level
// (Celik et al. 2008, J. Fluids Eng. 130, 078001).
#pragma once

#include "commands/campaign/CampaignCommand.hpp"
#include "spec/CaseSpec.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc::cli {

// The parameter refined, as the page names and shows it.
struct RefinementAxis {
    std::string name;      // page and figure name: "grid-loose", "timestep-dense"
    std::string symbol;    // "cell size", "time step"
    std::string unit;      // shown unit: "mm", "ms"
    double scale;          // from SI to the shown unit
    enum class Count { Cells, Steps } count;  // the second column of the page
};

// One level of the study: its spec (already refined) and its run folder's name.
struct RefinementLevel {
    double h;  // the refined parameter [SI]
    CaseSpec spec;
    std::string slug;
};

// --replicates N: the finest level run N more times, each with its
// pore-pressure solves ten times tighter than the one before, so that the
// page can say whether the change between the two finest levels stands out
// of the run-to-run scatter.
void addReplicatesOption(po::options_description& desc, int& replicates);

// Generates and runs every level and the finest level's `replicates`, then
// writes <out>/<axis.name>.md, .html, .csv and .png. `notes` closes the
// page (what the study varied, the paper's value). Returns the exit code.
int runRefinementStudy(const RefinementAxis& axis, const std::vector<RefinementLevel>& levels,
                       int replicates, double reportTime, const std::filesystem::path& out,
                       const RunOptions& runOptions, const std::string& heading, const std::string& notes,
                       Context& ctx);

// The levels of a study, smallest first; an InputError naming `option`
// when two are the same ("--steps: every step must be different").
std::vector<double> sortedDistinct(std::vector<double> levels, const std::string& option,
                                   const std::string& level);

// The paper's base-case H and L at time t, as one line of the page.
std::string paperLine(const std::filesystem::path& referenceData, const std::string& packing, double t);

}  // namespace gc::cli
