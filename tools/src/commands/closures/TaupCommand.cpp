#include "cli/Options.hpp"
#include "closures/ResponseTime.hpp"
#include "commands/closures/ClosuresCommands.hpp"
#include "common/Errors.hpp"

#include <fmt/ostream.h>

namespace gc::cli::closures {

namespace cl = gc::closures;

int taup(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse closures taup --model rz|engelund|new|c1 --c C --rep R [--n N] [--json]";
    std::string modelName;
    double c = 0.0;
    double Re = 0.0;
    cl::ResponseTimeParameters p;
    po::options_description desc("options");
    desc.add_options()
        ("model", po::value(&modelName)->required(), "tau_p model: rz (Eq. (23)), engelund (Eq. (24)), new (Eq. (27)), c1 (Eq. (C.1))")
        ("c", po::value(&c)->required(), "solid volume fraction, 0 <= c < 1")
        ("rep", po::value(&Re)->required(), "particle Reynolds number Re_p >= 0")
        ("json", "print JSON");
    addResponseTimeOptions(desc, p);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    gc::closures::validate(p);

    cl::ResponseTimeModel model;
    try {
        model = cl::parseResponseTimeModel(modelName);
    } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("--model: {}", e.what()));
    }
    requireInRange(c >= 0.0 && c < 1.0, "--c", c, "0 <= c < 1");
    requireInRange(Re >= 0.0, "--rep", Re, "Re_p >= 0");

    const double value = cl::tauPStar(model, c, Re, p);
    if (vm->count("json")) {
        fmt::print(ctx.out, "{{\"model\": \"{}\", \"c\": {:.10g}, \"Re_p\": {:.10g}, \"n\": {:.10g}, "
                            "\"tau_p_star\": {:.10g}}}\n",
                   modelName, c, Re, p.n, value);
    } else {
        fmt::print(ctx.out, "tau_p* = {:.6g}  (model {}, c = {:g}, Re_p = {:g}, n = {:g})\n", value,
                   modelName, c, Re, p.n);
    }
    return 0;
}

}  // namespace gc::cli::closures
