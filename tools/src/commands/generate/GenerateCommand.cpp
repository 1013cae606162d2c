#include "commands/generate/GenerateCommand.hpp"

#include "casegen/CaseWriter.hpp"
#include "cli/Options.hpp"
#include "common/Errors.hpp"

#include <fmt/ostream.h>

namespace gc::cli {

int generate(const Args& args, Context& ctx) {
    const std::string usage = "collapse generate SPEC.ini --out DIR [--set key=value]...";
    std::string spec;
    std::string out;
    std::vector<std::string> overrides;
    po::options_description desc("options");
    desc.add_options()
        ("spec", po::value(&spec)->required(), "case spec (INI; see cases/*.ini; its keys: collapse spec)")
        ("out", po::value(&out)->required(), "case directory to write")
        ("set", po::value(&overrides)->composing(), "override a spec value: key=value or section.key=value (repeatable)");
    po::positional_options_description positional;
    positional.add("spec", 1);
    const auto vm = parseOptions(desc, args, usage, ctx, positional);
    if (!vm) return 0;

    const CaseSpec caseSpec = readCaseSpec(spec, overrides);
    const auto outcome = writeCase(caseSpec, out);
    const auto& g = caseSpec.geometry;
    const std::string deposit = g.deposit == "pile"
        ? fmt::format("a deposit at rest, slope {:g}", g.pileSlope)
        : fmt::format("c_i = {:g}", g.ci);
    fmt::print(ctx.out, "{} {} ({}, {}, tau_p model {})\n",
               outcome == WriteOutcome::Written ? "wrote" : "unchanged", out, caseSpec.gridDescription(), deposit,
               gc::closures::toString(caseSpec.responseTimeModel));
    return 0;
}

}  // namespace gc::cli
