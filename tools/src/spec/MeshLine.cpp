#include "spec/MeshLine.hpp"

#include <fmt/format.h>

#include <cmath>

namespace gc {

int MeshLine::cells() const {
    int n = 0;
    for (const auto& s : sections) n += s.cells;
    return n;
}

double MeshLine::fineEnd() const { return sections.size() > 1 ? sections.front().length : 0.0; }

std::vector<double> MeshLine::centres() const {
    std::vector<double> result;
    double edge = 0;
    for (const auto& s : sections) {
        // blockMesh's progression: the section's length over its cells, each
        // r times the one before, r^(cells - 1) = expansion
        const double r = s.cells > 1 ? std::pow(s.expansion, 1.0 / (s.cells - 1)) : 1.0;
        double size = std::abs(r - 1) < 1e-12 ? s.length / s.cells : s.length * (r - 1) / (std::pow(r, s.cells) - 1);
        for (int i = 0; i < s.cells; ++i, size *= r) {
            result.push_back(edge + 0.5 * size);
            edge += size;
        }
    }
    return result;
}

std::string MeshLine::grading() const {
    if (sections.size() == 1 && sections.front().expansion == 1) return "1";
    std::string text = "(";
    for (const auto& s : sections) text += fmt::format(" ({:.10g} {} {:.10g})", s.length, s.cells, s.expansion);
    return text + " )";
}

MeshLine meshLine(double length, double fine, double cell, double coarse) {
    const double tiny = 1e-9 * length;
    // Whole cells over at least `fine`, so that any grid of a study can keep it
    const int fineCells = static_cast<int>(std::ceil(fine / cell - 1e-9));
    const double fineLength = fineCells * cell;
    if (fine <= 0 || fineLength >= length - tiny || coarse <= cell + tiny) {
        return {{{length, static_cast<int>(std::lround(length / cell)), 1}}};
    }
    MeshLine line{{{fineLength, fineCells, 1}}};
    const double rest = length - fineLength;
    double grown = 0;  // the transition's length
    double size = cell;
    int growing = 0;
    while (size * kMeshGrowth < coarse && grown + size * kMeshGrowth <= rest) {
        size *= kMeshGrowth;
        grown += size;
        ++growing;
    }
    const double remaining = rest - grown;
    if (growing > 0) {
        // A remainder under half the last grown cell stretches the transition
        // instead of making a sliver of a cell at the far wall
        const bool absorb = remaining < 0.5 * size;
        line.sections.push_back({absorb ? rest : grown, growing, std::pow(kMeshGrowth, growing - 1)});
        if (absorb) return line;
    }
    // Cells no larger than `coarse`, the last grown cell's neighbours
    line.sections.push_back({remaining, static_cast<int>(std::ceil(remaining / coarse - 1e-9)), 1});
    return line;
}

}  // namespace gc
