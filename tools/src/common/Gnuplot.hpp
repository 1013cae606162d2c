// Figures through gnuplot: a script file beside its data, rendered to PNG.
// The script stays in the output folder, so every figure can be regenerated
// or restyled by hand.
#pragma once

#include <filesystem>
#include <string>

namespace gc {

// Writes `script` (which starts with gnuplotPreamble(name, ...)) to
// <dir>/<name>.gp and runs gnuplot on it in `dir`; the figure, <name>.png,
// is drawn beside it under a temporary name and renamed once complete, so
// a failed or killed gnuplot leaves the previous figure. Throws Failure,
// with the tail of gnuplot's output, when it fails.
void renderGnuplot(const std::filesystem::path& dir, const std::string& name,
                   const std::string& script);

// The common preamble: PNG via cairo, 800x600, grid, key. The output is
// <name>.png, unless gnuplot is given another `outfile` (renderGnuplot's
// temporary name); `gnuplot <name>.gp` by hand redraws <name>.png.
std::string gnuplotPreamble(const std::string& name, const std::string& title);

}  // namespace gc
