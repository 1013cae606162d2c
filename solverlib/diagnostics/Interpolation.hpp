// Linear interpolation in a series sorted by x, for any point type: the one
// copy behind profile heights and measured-against-simulated comparisons.
#pragma once

#include <algorithm>

namespace gc::diagnostics {

// Requires front.x <= x <= back.x; `value` reads the ordinate of a point.
template <class Points, class Value>
double interpolateSorted(const Points& points, double x, Value value) {
    const auto hi = std::lower_bound(points.begin(), points.end(), x,
                                     [](const auto& p, double v) { return p.x < v; });
    if (hi == points.begin()) return value(*hi);
    const auto lo = hi - 1;
    return value(*lo) + (value(*hi) - value(*lo)) * (x - lo->x) / (hi->x - lo->x);
}

}  // namespace gc::diagnostics
