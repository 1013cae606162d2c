#include "cli/Options.hpp"
#include "commands/closures/ClosuresCommands.hpp"
#include "common/Errors.hpp"
#include "report/ClosureSeries.hpp"

#include <fmt/ostream.h>

namespace gc::cli::closures {

namespace {

struct RangeOptions {
    std::string quantity = "taup";
    std::string vary = "c";
    double from = 0.0;
    double to = 0.6;
    int points = 61;
    bool log = false;
    double c = 0.5;
    double Re = 0.1;
};

std::vector<double> samples(const RangeOptions& o) {
    return o.log ? logRange(o.from, o.to, o.points) : linearRange(o.from, o.to, o.points);
}

void checkRange(const RangeOptions& o) {
    if (o.quantity != "taup" && o.quantity != "cr") {
        throw InputError(fmt::format("--quantity '{}': valid quantities are taup, cr", o.quantity));
    }
    if (o.vary != "c" && o.vary != "rep") {
        throw InputError(fmt::format("--vary '{}': valid choices are c, rep", o.vary));
    }
    if (o.quantity == "cr" && o.vary != "rep") {
        throw InputError("--quantity cr is a function of Re_p: use --vary rep");
    }
    requireInRange(o.points >= 2, "--points", o.points, ">= 2");
    requireInRange(o.c >= 0.0 && o.c < 1.0, "--c", o.c, "0 <= c < 1");
    requireInRange(o.Re >= 0.0, "--rep", o.Re, "Re_p >= 0");
    const double lo = std::min(o.from, o.to);
    const double hi = std::max(o.from, o.to);
    if (o.vary == "c") {
        requireInRange(lo >= 0.0 && hi < 1.0, o.from < 0.0 ? "--from" : "--to",
                       o.from < 0.0 ? o.from : o.to, "0 <= c < 1");
    } else {
        requireInRange(lo >= 0.0, "--from", lo, "Re_p >= 0");
    }
    if (o.log) requireInRange(lo > 0.0, "--from", lo, "> 0 with --log");
}

}  // namespace

int table(const Args& args, Context& ctx) {
    const std::string usage =
        "collapse closures table [--quantity taup|cr] [--vary c|rep] [--from A --to B "
        "--points N] [--log] [--c C] [--rep R] [--n N] [--out FILE.csv]";
    RangeOptions o;
    gc::closures::ResponseTimeParameters p;
    std::string out;
    po::options_description desc("options");
    desc.add_options()
        ("quantity", po::value(&o.quantity)->default_value(o.quantity), "taup (tau_p* of every model) or cr (roots of Eq. (28))")
        ("vary", po::value(&o.vary)->default_value(o.vary), "the variable of the range: c or rep")
        ("from", po::value(&o.from)->default_value(o.from), "first value of the range")
        ("to", po::value(&o.to)->default_value(o.to), "last value of the range")
        ("points", po::value(&o.points)->default_value(o.points), "number of values")
        ("log", "space the values logarithmically")
        ("c", po::value(&o.c)->default_value(o.c), "fixed c when --vary rep")
        ("rep", po::value(&o.Re)->default_value(o.Re), "fixed Re_p when --vary c")
        ("out", po::value(&out), "CSV file to write (default: standard output)");
    addResponseTimeOptions(desc, p);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    gc::closures::validate(p);
    o.log = vm->count("log") > 0;
    checkRange(o);

    const auto values = samples(o);
    const Table t = o.quantity == "cr" ? criticalConcentrationOverReynolds(values, p)
                    : o.vary == "c"    ? responseTimeOverConcentration(values, o.Re, p)
                                       : responseTimeOverReynolds(o.c, values, p);
    if (out.empty()) {
        writeCsv(t, ctx.out);
    } else {
        writeCsvFile(t, out);
        fmt::print(ctx.out, "wrote {} ({} rows)\n", out, t.rows.size());
    }
    return 0;
}

}  // namespace gc::cli::closures
