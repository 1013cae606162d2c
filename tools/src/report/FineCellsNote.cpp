#include "report/FineCellsNote.hpp"

#include "results/RunResults.hpp"
#include "run/RunState.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace gc {

namespace fs = std::filesystem;

std::string fineCellsNote(const std::vector<fs::path>& runs) {
    std::vector<std::string> left;
    for (const auto& run : runs) {
        if (readRunState(run).status != RunStatus::Done) continue;
        const double past = readRunResults(run).reachPastFineCells();
        if (past > 0) left.push_back(fmt::format("{} ({:.2f} cm)", run.filename().string(), 100 * past));
    }
    if (left.empty()) return {};
    return fmt::format("\nLeft the fine cells of their graded grid (the c = 0.1 contour past mesh.fine_length "
                       "or fine_height, by): {}. Their numbers are partly the coarse cells'; rerun them with "
                       "fine cells that cover them (--set mesh.fine_length=..., fine_height=...) or uniform "
                       "cells (--set mesh.coarse_cell_size=0).\n",
                       fmt::join(left, ", "));
}

}  // namespace gc
