#include "common/Gnuplot.hpp"

#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"

#include <fmt/format.h>

#include <cstdlib>

namespace gc {

namespace {

std::string gnuplotProgram() {
    const char* configured = std::getenv("GC_GNUPLOT");
    return configured ? configured : "gnuplot";
}

}  // namespace

void renderGnuplot(const std::filesystem::path& dir, const std::string& name,
                   const std::string& script) {
    const std::string program = gnuplotProgram();
    if (!programAvailable(program)) {
        throw Failure(fmt::format(
            "'{}' not found: figures need gnuplot (Debian package gnuplot-nox; scripts/setup "
            "installs it), or set GC_GNUPLOT to its path",
            program));
    }
    const auto scriptPath = dir / (name + ".gp");
    const auto log = dir / (name + ".gnuplot.log");
    const auto png = dir / (name + ".png");
    const auto tmp = temporaryFor(png);
    writeFileAtomically(scriptPath, script);
    std::filesystem::remove(log);
    const auto result = runProcess(
        {program, "-e", fmt::format("outfile = '{}'", tmp.filename().string()), scriptPath.filename().string()},
        dir, log);
    if (result.exitCode != 0) {
        abandonWrite(tmp, png, fmt::format("gnuplot failed on {} (exit {}):\n{}", scriptPath.string(),
                                           result.exitCode, tailOfFile(log, 10)));
    }
    replaceWith(tmp, png);
    std::filesystem::remove(log);
}

std::string gnuplotPreamble(const std::string& name, const std::string& title) {
    return fmt::format(
        "set terminal pngcairo enhanced size 800,600 font 'sans,12'\n"
        "if (!exists(\"outfile\")) outfile = '{}.png'\n"
        "set output outfile\n"
        "set datafile separator ','\n"
        "set title \"{}\"\n"
        "set grid\n"
        "set key top right box opaque\n",
        name, title);
}

}  // namespace gc
