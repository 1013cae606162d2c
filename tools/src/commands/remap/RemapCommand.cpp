#include "commands/remap/RemapCommand.hpp"

#include "cli/Options.hpp"
#include "common/Errors.hpp"
#include "run/Remap.hpp"
#include "spec/CaseSpec.hpp"

#include <fmt/ostream.h>

#include <filesystem>

namespace gc::cli {

namespace fs = std::filesystem;

int remap(const Args& args, Context& ctx) {
    const std::string usage = "collapse remap RUN --time T --out DIR [--set key=value]...";
    std::string run;
    double time = 0;
    std::string out;
    std::vector<std::string> overrides;
    po::options_description desc("options");
    desc.add_options()
        ("run", po::value(&run)->required(), "a case directory of collapse generate, run to --time")
        ("time", po::value(&time)->required(), "its written time to start from [s]")
        ("out", po::value(&out)->required(), "case directory to write")
        ("set", po::value(&overrides)->composing(),
         "change the run's spec: key=value, e.g. mesh.cell_size=0.00075 (repeatable)");
    po::positional_options_description positional;
    positional.add("run", 1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;

    requireInRange(time > 0, "--time", time, "> 0, a time the run wrote");
    const fs::path specFile = fs::path(run) / "case-spec.ini";
    if (!fs::exists(specFile)) {
        throw InputError(fmt::format("{}: not a case of collapse generate (no case-spec.ini)", run));
    }
    const CaseSpec spec = readCaseSpec(specFile, overrides);
    const std::string from = remapCase(spec, run, time, out);
    fmt::print(ctx.out, "wrote {} ({}) with the fields of {} at t = {}; "
               "`collapse run {}` runs it on from there\n",
               out, spec.gridDescription(), run, from, out);
    return 0;
}

}  // namespace gc::cli
