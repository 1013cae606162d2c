// Figures of the paper's closures: Fig. 1 (a, b) and Fig. C.1.
#include "cli/Options.hpp"
#include "commands/closures/ClosuresCommands.hpp"
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "report/ClosureSeries.hpp"

#include <fmt/ostream.h>

#include <filesystem>

namespace gc::cli::closures {

namespace fs = std::filesystem;

namespace {

// tau_p* of the four models, columns 3-6 of the table, against column `x`.
std::string responseTimeCurves(const std::string& csv, int x) {
    return fmt::format(
        "plot '{0}' every ::1 using {1}:3 with lines lw 2 dt 1 title 'RZ, Eq. (23)', \\\n"
        "     '{0}' every ::1 using {1}:4 with lines lw 2 dt 2 title 'Engelund, Eq. (24)', \\\n"
        "     '{0}' every ::1 using {1}:5 with lines lw 3 dt 1 title 'new, Eq. (27)', \\\n"
        "     '{0}' every 12::1 using {1}:6 with points pt 6 ps 0.8 title 'new as Eq. (C.1)'\n",
        csv, x);
}

void figure1a(const fs::path& dir, const gc::closures::ResponseTimeParameters& p) {
    writeCsvFile(responseTimeOverConcentration(linearRange(0.001, 0.6, 600), 0.1, p),
                 dir / "fig1a_taup_vs_c.csv");
    renderGnuplot(dir, "fig1a_taup_vs_c",
                  gnuplotPreamble("fig1a_taup_vs_c", "(a) Re_p = 0.1") +
                      "set logscale y\nset format y '10^{%L}'\n"
                      "set xlabel 'c, solid volume fraction [-]'\n"
                      "set ylabel 'τ_p^* = τ_p ν_f ρ_f / (d^2 ρ_s) [-]'\n"
                      "set xrange [0:0.6]\nset yrange [1e-4:10]\n" +
                      responseTimeCurves("fig1a_taup_vs_c.csv", 1));
}

void figure1b(const fs::path& dir, const gc::closures::ResponseTimeParameters& p) {
    writeCsvFile(responseTimeOverReynolds(0.5, logRange(0.01, 10.0, 200), p),
                 dir / "fig1b_taup_vs_rep.csv");
    renderGnuplot(dir, "fig1b_taup_vs_rep",
                  gnuplotPreamble("fig1b_taup_vs_rep", "(b) c = 0.5") +
                      "set logscale xy\nset format y '10^{%L}'\nset format x '10^{%L}'\n"
                      "set xlabel 'Re_p = |u^f - u^s| d / ν_f [-]'\n"
                      "set ylabel 'τ_p^* [-]'\nset key bottom left box opaque\n" +
                      responseTimeCurves("fig1b_taup_vs_rep.csv", 2));
}

void figureC1(const fs::path& dir, const gc::closures::ResponseTimeParameters& p) {
    writeCsvFile(criticalConcentrationOverReynolds(logRange(0.1, 10.0, 200), p),
                 dir / "figC1_cr_vs_rep.csv");
    renderGnuplot(
        dir, "figC1_cr_vs_rep",
        gnuplotPreamble("figC1_cr_vs_rep",
                        fmt::format("c_r of Eq. (28), a_E = {:g}, b_E = {:g}", p.aE, p.bE)) +
            "set logscale x\n"
            "set xlabel 'Re_p [-]'\nset ylabel 'c_r [-]'\nset yrange [0:0.6]\n"
            "set key center right box opaque\n"
            "plot 'figC1_cr_vs_rep.csv' every ::1 using 1:3 with lines lw 3 title 'upper root (c_r used)', \\\n"
            "     'figC1_cr_vs_rep.csv' every ::1 using 1:2 with lines lw 2 dt 2 title 'lower root'\n");
}

}  // namespace

int plot(const Args& args, Context& ctx) {
    const std::string usage = "collapse closures plot [--out-dir DIR] [--n N]";
    std::string outDir = "closure-figures";
    gc::closures::ResponseTimeParameters p;
    po::options_description desc("options");
    desc.add_options()
        ("out-dir", po::value(&outDir)->default_value(outDir), "folder for the PNG figures, their CSV data and gnuplot scripts");
    addResponseTimeOptions(desc, p);
    const auto vm = parseOptions(desc, args, usage, ctx);
    if (!vm) return 0;
    gc::closures::validate(p);

    const fs::path dir(outDir);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError(fmt::format("--out-dir {}: {}", outDir, ec.message()));
    figure1a(dir, p);
    figure1b(dir, p);
    figureC1(dir, p);
    fmt::print(ctx.out, "wrote {0}/fig1a_taup_vs_c.png, {0}/fig1b_taup_vs_rep.png, {0}/figC1_cr_vs_rep.png\n",
               outDir);
    return 0;
}

}  // namespace gc::cli::closures
