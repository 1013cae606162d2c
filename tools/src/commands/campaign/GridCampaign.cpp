// `collapse campaign grid`: one of the paper's cases on several grids, the
// quantities of Tables 3 and 4 at their time on each, and how far the finest
// grid is from converged (observed order, Richardson extrapolation, GCI).
#include "commands/campaign/CampaignCommand.hpp"
#include "commands/campaign/RefinementStudy.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "studies/GridConvergence.hpp"
#include "studies/Sensitivity.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

namespace fs = std::filesystem;

int gridCampaign(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse campaign grid --out DIR --packing loose|dense --cell-sizes M M M... "
        "[--set key=value]... [--replicates N] [--jobs N]";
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
    int replicates = 0;
    addReplicatesOption(desc, replicates);
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = common.engine.resolve(*vm);

    const PackingCase packed = packingCase(packing);
    const fs::path specFile = fs::path(common.cases) / packed.spec;
    std::vector<CaseSpec> specs;
    for (double h : sortedDistinct(cellSizes, "cell-sizes", "grid")) {  // every grid is checked before anything is written
        auto o = overrides;
        o.push_back(fmt::format("mesh.cell_size={:.17g}", h));
        o.push_back(fmt::format("time.end={:g}", packed.time));
        specs.push_back(readCaseSpec(specFile, o));
        requireWholeColumn(specs.back(), specFile.string());
    }
    std::vector<RefinementLevel> levels;
    for (const auto& spec : specs) {
        levels.push_back({spec.cellSize, spec, variantSlug(fmt::format("cell_size={:g}", spec.cellSize))});
    }
    const RefinementAxis axis{"grid-" + packing, "cell size", "mm", 1000,
                              RefinementAxis::Count::Cells};
    return runRefinementStudy(axis, levels, replicates, packed.time, out, runOptions,
                              fmt::format("# Grid convergence, {} packing ({}), t = {:g} s", packing,
                                          packed.spec, packed.time),
                              paperLine(common.referenceData, packing, packed.time), ctx);
}

}  // namespace gc::cli
