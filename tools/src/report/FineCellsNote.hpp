// Whether a campaign's runs stayed on the fine cells of their graded grid
// (mesh.fine_length, fine_height; docs/numerics.md, "Graded mesh").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

// A Markdown paragraph naming the finished runs whose grains (c >= 0.1)
// reached past the fine cells of their graded grid, and how far: beyond
// them a run is not on the grid its table names. Empty when none did.
std::string fineCellsNote(const std::vector<std::filesystem::path>& runs);

}  // namespace gc
