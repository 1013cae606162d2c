#include "cli/Options.hpp"
#include "closures/ResponseTime.hpp"
#include "commands/closures/ClosuresCommands.hpp"

#include <fmt/ostream.h>
#include <fmt/ranges.h>

namespace gc::cli::closures {

namespace cl = gc::closures;

int cr(const Args& args, Context& ctx) {
    const std::string usage = "collapse closures cr --rep R [--n N] [--json]";
    double Re = 0.0;
    cl::ResponseTimeParameters p;
    po::options_description desc("options");
    desc.add_options()
        ("rep", po::value(&Re)->required(), "particle Reynolds number Re_p >= 0")
        ("json", "print JSON");
    addResponseTimeOptions(desc, p);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    gc::closures::validate(p);
    requireInRange(Re >= 0.0, "--rep", Re, "Re_p >= 0");

    const double value = cl::criticalConcentration(Re, p);
    const auto roots = cl::criticalConcentrations(Re, p);
    if (vm->count("json")) {
        fmt::print(ctx.out, "{{\"Re_p\": {:.10g}, \"c_r\": {:.10g}, \"roots\": [{:.10g}]}}\n", Re,
                   value, fmt::join(roots, ", "));
    } else {
        fmt::print(ctx.out, "c_r = {:.6g}  (Re_p = {:g}; roots of Eq. (28): {:.6g})\n", value, Re,
                   fmt::join(roots, ", "));
    }
    return 0;
}

}  // namespace gc::cli::closures
