// Height and runout of a concentration contour, from cell samples: the H and
// L of Tables 3 and 4 (contour c = 0.5) and of the visible front (c = 0.1).
// Plain C++17 on (x, y, c) samples, so the same code serves the in-run
// function object (after gathering cells to one rank) and offline extraction.
//
// The mesh is assumed to be made of vertical columns of cells (blockMesh
// grids: uniform or graded, any number of blocks side by side); columns are
// the cells whose centres share x within a tolerance.
#pragma once

#include <vector>

namespace gc::diagnostics {

struct CellSample {
    double x;   // cell centre, horizontal [m]
    double y;   // cell centre, vertical [m]
    double c;   // solid volume fraction
};

struct ProfilePoint {
    double x;   // column centre [m]
    double h;   // contour height in that column [m], 0 where no cell reaches the level
};

struct ContourMetrics {
    double height = 0.0;    // H: highest point of the deposit's contour [m]
    double runout = 0.0;    // L: where the deposit's contour ends along the columns [m]
    std::vector<ProfilePoint> profile;  // h(x), ascending x
};

// The contour c = level: in each column, h is where c falls through `level`
// above the topmost cell with c >= level, linearly interpolated between cell
// centres (the top boundary, `yTop`, when the top cell is above the level).
// The deposit is the run of adjacent columns that reach the level, starting
// from the first one (the column's wall side); H is its highest h and L is
// where the column maximum of c falls through `level` at its end,
// interpolated between column centres. Columns that reach the level beyond
// a gap (grains carried to the far wall) are in the profile but not in H
// and L. With a sharp step in c the contour sits within half a cell of the
// step; cell size sets the accuracy.
ContourMetrics contourMetrics(std::vector<CellSample> cells, double level, double yTop);

// h(x) by linear interpolation of a profile; 0 outside it.
double profileHeightAt(const std::vector<ProfilePoint>& profile, double x);

}  // namespace gc::diagnostics
