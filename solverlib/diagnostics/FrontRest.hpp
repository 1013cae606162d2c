// Whether a deposit has come to rest: none of its fronts (the runouts L of
// its contours) has moved by a given distance over a trailing window of
// time. Plain C++17, so that the in-run function object, which ends a run
// once its deposit is at rest, and the tests share it.
#pragma once

#include <deque>
#include <utility>
#include <vector>

namespace gc::diagnostics {

struct RestCriterion {
    double window = 0.0;     // [s]: the span over which the fronts must stand; 0: never at rest
    double distance = 1e-3;  // [m]: the least motion over the window that counts as moving
};

class FrontRest {
public:
    explicit FrontRest(RestCriterion criterion) : criterion_(criterion) {}

    // Adds the fronts at time t (one per contour, the same contours each
    // time) and returns whether, over the window ending at t, every front
    // has stayed within the distance of where it was: only once the samples
    // span the whole window.
    bool add(double t, const std::vector<double>& fronts);

    const RestCriterion& criterion() const { return criterion_; }

private:
    RestCriterion criterion_;
    std::deque<std::pair<double, std::vector<double>>> samples_;  // oldest first
};

}  // namespace gc::diagnostics
