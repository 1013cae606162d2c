// The cells along one side of the tank: square cells of the grid's size
// from the wall at 0 to `fine`, then cells growing by kMeshGrowth a cell up
// to `coarse`, then cells of about `coarse` to the far wall. The grains stay
// in the fine part; the clear water beyond it needs no fine cells.
#pragma once

#include <string>
#include <vector>

namespace gc {

// Growth of one cell over the one before it in the transition: below the 1.2
// meshing guides allow, so that the discretisation error of the graded cells
// stays that of the uniform ones.
inline constexpr double kMeshGrowth = 1.1;

// A run of cells of one geometric progression: blockMesh's multi-grading
// section (length, cells, expansion = the last cell over the first).
struct MeshSection {
    double length = 0;
    int cells = 0;
    double expansion = 1;
};

struct MeshLine {
    std::vector<MeshSection> sections;

    int cells() const;
    // Where the cells of the grid's size end; 0 when they fill the line
    double fineEnd() const;
    // The cell centres from the wall at 0, as blockMesh places them
    std::vector<double> centres() const;
    // blockMesh's grading of the line: "1", or the sections' list
    std::string grading() const;
};

// The line of `length` with cells of `cell` to `fine` (rounded up to whole
// cells) and of up to `coarse` beyond; uniform when fine >= length or
// coarse <= cell. `length` is a whole multiple of `cell` (the spec checks it).
MeshLine meshLine(double length, double fine, double cell, double coarse);

}  // namespace gc
