#include "app/Collapse.hpp"

#include "cli/ArgumentFiles.hpp"
#include "closures/Parameters.hpp"
#include "common/Errors.hpp"

#include "commands/bench/BenchCommand.hpp"
#include "commands/campaign/CampaignCommand.hpp"
#include "commands/closures/ClosuresCommands.hpp"
#include "commands/extract/ExtractCommand.hpp"
#include "commands/figures/FiguresCommand.hpp"
#include "commands/generate/GenerateCommand.hpp"
#include "commands/remap/RemapCommand.hpp"
#include "commands/report/ReportCommand.hpp"
#include "commands/run/RunCommand.hpp"
#include "commands/spec/SpecCommand.hpp"
#include "commands/validate/ValidateCommand.hpp"

#include <fmt/ostream.h>

#include <ostream>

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
        {"remap", "a case that starts from a run's fields at a written time, on another grid or settings",
         remap},
        {"spec", "the keys of a case spec: type, default, allowed range, meaning", spec},
        {"run", "run case directories locally, a few at a time, resumable", runCommand},
        {"extract", "turn finished runs into HDF5 files (docs/hdf5-schema.md)", extract},
        {"figures", "the paper's field figures (Figs. 4, 5) of a run, through ParaView's reader", figures},
        {"animate", "an MP4 of a run's collapse, one frame per written time", animate},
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

int run(const Args& args, Context& ctx) {
    const auto fail = [&](ExitCode code, const std::string& message) {
        fmt::print(ctx.err, "collapse: error: {}\n", message);
        return static_cast<int>(code);
    };
    try {
        return dispatch(topLevelCommands(), "collapse", expandArgumentFiles(args), ctx);
    } catch (const UsageError& e) {
        const int code = fail(ExitCode::Usage, e.what());
        if (!e.usage().empty()) fmt::print(ctx.err, "{}\n", e.usage());
        return code;
    } catch (const InputError& e) {
        return fail(ExitCode::InvalidInput, e.what());
    } catch (const Busy& e) {
        return fail(ExitCode::Busy, e.what());
    } catch (const gc::closures::ParameterError& e) {
        return fail(ExitCode::InvalidInput, e.what());
    } catch (const std::exception& e) {
        return fail(ExitCode::Failure, e.what());
    }
}

}  // namespace gc::cli
