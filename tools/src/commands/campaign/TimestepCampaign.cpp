// `collapse campaign timestep`: one of the paper's cases at a sequence of
// time steps, the quantities of Tables 3 and 4 at the report time for each,
// and how far the smallest step is from converged (observed order,
// Richardson extrapolation to dt -> 0, GCI), as the grid campaign does for
// the cell size.
#include "commands/campaign/CampaignCommand.hpp"
#include "commands/campaign/RefinementStudy.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "studies/Sensitivity.hpp"

#include <fmt/ostream.h>


namespace gc::cli {

namespace fs = std::filesystem;

namespace {

// The spec with every step limit scaled by the same factor as the cap, so
// that the step itself is refined wherever the Courant number, the dense
// Courant number or the change of c in packed cells set it; the change of
// c that makes a step quiet (fewer outer iterations) scales with them, so
// that the same states of the flow are quiet at every level.
CaseSpec withStep(const fs::path& specFile, const std::vector<std::string>& overrides, double step,
                  double reportTime) {
    auto o = overrides;
    o.push_back(fmt::format("time.end={:g}", reportTime));
    const CaseSpec base = readCaseSpec(specFile, o);
    const double r = step / base.time.maxDeltaT;
    o.push_back(fmt::format("time.max_delta_t={:.17g}", step));
    o.push_back(fmt::format("time.max_co={:.17g}", r * base.time.maxCo));
    o.push_back(fmt::format("time.max_co_dense={:.17g}", r * base.time.maxCoDense));
    o.push_back(fmt::format("time.max_delta_c={:.17g}", r * base.time.maxDeltaC));
    o.push_back(fmt::format("time.quiet_delta_c={:.17g}", r * base.time.quietDeltaC));
    return readCaseSpec(specFile, o);
}

}  // namespace

int timestepCampaign(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse campaign timestep --out DIR --packing loose|dense --steps S S S... "
        "[--time T] [--set key=value]... [--replicates N] [--jobs N]";
    std::string out, packing;
    std::vector<double> steps;
    std::vector<std::string> overrides;
    double reportTime = 0;
    CampaignOptions common;
    po::options_description desc("options");
    desc.add_options()
        ("out", po::value(&out)->required(), "campaign folder; a rerun resumes it")
        ("packing", po::value(&packing)->required(), "loose (Case 2, t = 0.66 s) or dense (Case 3, t = 9 s)")
        ("steps", po::value(&steps)->multitoken()->required(),
         "largest time steps [s], three or more for an estimate; the Courant and packing limits "
         "are scaled with each")
        ("time", po::value(&reportTime), "report time [s] (default: the packing's, Table 3 or 4)")
        ("set", po::value(&overrides)->composing(),
         "override a spec value at every step, e.g. mesh.cell_size=0.001 (repeatable)");
    int replicates = 0;
    addReplicatesOption(desc, replicates);
    addCampaignOptions(desc, common);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    const RunOptions runOptions = common.engine.resolve(*vm);

    const PackingCase packed = packingCase(packing);
    if (!vm->count("time")) reportTime = packed.time;
    if (!(reportTime > 0)) throw InputError(fmt::format("--time {:g}: must be > 0", reportTime));
    const fs::path specFile = fs::path(common.cases) / packed.spec;
    std::vector<RefinementLevel> levels;
    for (double step : sortedDistinct(steps, "steps", "step")) {  // every level is checked before anything is written
        if (!(step > 0)) throw InputError(fmt::format("--steps {:g}: a step must be > 0", step));
        levels.push_back({step, withStep(specFile, overrides, step, reportTime),
                          variantSlug(fmt::format("max_delta_t={:g}", step))});
    }
    const RefinementAxis axis{"timestep-" + packing, "time step", "ms", 1000, RefinementAxis::Count::Steps};
    const CaseSpec& spec = levels.front().spec;
    return runRefinementStudy(
        axis, levels, replicates, reportTime, out, runOptions,
        fmt::format("# Time-step convergence, {} packing ({}), {:g} mm cells, t = {:g} s", packing,
                    packed.spec, 1000 * spec.cellSize, reportTime),
        fmt::format("Each level's largest step is the time step above; its Courant limits and its "
                    "limit on the change of c in packed cells are scaled with it, and so is the change "
                    "of c below which a step is quiet (at the smallest: max_co {:g}, max_co_dense {:g}, "
                    "max_delta_c {:g}, quiet_delta_c {:g}).\n",
                    spec.time.maxCo, spec.time.maxCoDense, spec.time.maxDeltaC, spec.time.quietDeltaC) +
            paperLine(common.referenceData, packing, reportTime),
        ctx);
}

}  // namespace gc::cli
