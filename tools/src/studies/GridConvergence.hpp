// Grid convergence of a result measured on several grids: the observed
// order, the Richardson extrapolation and the grid convergence index of the
// finest grid, as in Celik et al. (2008), "Procedure for estimation and
// reporting of uncertainty due to discretization in CFD applications",
// J. Fluids Eng. 130, 078001.
#pragma once

#include "spec/CaseSpec.hpp"

#include <string>
#include <vector>

namespace gc {

enum class Convergence {
    Monotone,     // the changes keep their sign and shrink: the estimate below holds
    Oscillatory,  // the changes alternate in sign: no order can be observed
    Diverging,    // the changes keep their sign and grow with refinement
    Unchanged,    // the two finer grids agree exactly: nothing to extrapolate
};

struct GridEstimate {
    Convergence convergence = Convergence::Unchanged;
    double order = 0;          // observed order p
    double extrapolated = 0;   // phi at zero cell size (Richardson)
    double gciFine = 0;        // GCI of the finest grid, relative (0.05 = 5 %)
};

// From the three finest grids of `cellSizes` (any order, all different)
// and their values `phi`. Throws InputError when there are fewer than
// three grids or the sizes repeat.
GridEstimate gridEstimate(const std::vector<double>& cellSizes, const std::vector<double>& phi);

std::string toString(Convergence c);

// Below this observed order a monotone series is not extrapolated: on
// halved levels it would put the limit more than 2.4 times the last change
// beyond the finest value (at order 0, anywhere), where first- and
// second-order schemes in their asymptotic range show an order near 1 or 2.
inline constexpr double kLeastAsymptoticOrder = 0.5;

// Monotone with an order of at least kLeastAsymptoticOrder: the
// extrapolation and the GCI mean something.
bool inAsymptoticRange(const GridEstimate& e);

// The spread (largest minus smallest) of one level's replicates: runs that
// differ only by a perturbation far below the discretisation's, so that
// it measures how much the flow amplifies round-off. NaN values (runs not
// finished) are left out; NaN with fewer than two values.
double replicateSpread(const std::vector<double>& values);

// A grid study compares the same initial column on every grid: throws
// InputError naming mesh.cell_size, the spec and the column's size when the
// cells do not tile the column exactly (its cell-centred fill would then
// hold a different volume on each grid).
void requireWholeColumn(const CaseSpec& spec, const std::string& where);

}  // namespace gc
