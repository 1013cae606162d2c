#include "cli/Commands.hpp"

#include "commands/bench/Bench.hpp"
#include "commands/campaign/Campaign.hpp"
#include "commands/closures/ClosuresCommands.hpp"
#include "commands/extract/Extract.hpp"
#include "commands/generate/Generate.hpp"
#include "commands/report/Report.hpp"
#include "commands/run/Run.hpp"
#include "commands/validate/Validate.hpp"

namespace gc::cli {

const std::vector<Command>& topLevelCommands() {
    static const std::vector<Command> table = {
        {"closures", "evaluate, tabulate and plot the paper's closures (tau_p, c_r)",
         [](const Args& args, Context& ctx) {
             return dispatch(closuresCommands(), "collapse closures", args, ctx);
         }},
        {"bench", "time this solver against twoPhaseEulerFoam on the same case (run on purpose)", bench},
        {"campaign", "the validation campaign in one command (campaign validate)", campaign},
        {"generate", "write an OpenFOAM case directory from a case spec", generate},
        {"run", "run case directories locally, a few at a time, resumable", runCommand},
        {"extract", "turn finished runs into HDF5 files (docs/hdf5-schema.md)", extract},
        {"report", "Markdown and HTML report with figures of runs against the experiments", report},
        {"validate", "compare a run with the paper and the experiments; fail over tolerance", validate},
    };
    return table;
}

const std::vector<Command>& closuresCommands() {
    static const std::vector<Command> table = {
        {"taup", "dimensionless particle response time tau_p* of one model", closures::taup},
        {"cr", "critical concentration c_r of Eq. (28)", closures::cr},
        {"table", "CSV of tau_p* or c_r over a range of c or Re_p", closures::table},
        {"plot", "PNG figures of the paper's Fig. 1 and Fig. C.1", closures::plot},
    };
    return table;
}

}  // namespace gc::cli
