// Figures through gnuplot: a script file beside its data, rendered to PNG.
// The script stays in the output folder, so every figure can be regenerated
// or restyled by hand.
#pragma once

#include <filesystem>
#include <string>

namespace gc {

// Writes `script` to <dir>/<name>.gp and runs gnuplot on it in `dir`.
// Throws Failure, with the tail of gnuplot's output, when it fails.
void renderGnuplot(const std::filesystem::path& dir, const std::string& name,
                   const std::string& script);

// The common preamble: PNG via cairo, 800x600, grid, key.
std::string gnuplotPreamble(const std::string& pngName, const std::string& title);

}  // namespace gc
