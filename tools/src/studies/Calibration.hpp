// Calibration against the experiment: a misfit of a run's fronts and
// surfaces to the digitized measurements, and its derivative-free
// minimisation over the unit cube of the factors (NLopt's Nelder-Mead
// simplex: it needs no model of the misfit, which the grid makes noisy).
#pragma once

#include "studies/MorrisScreening.hpp"
#include "validation/Validation.hpp"

#include <functional>
#include <vector>

namespace gc {

// The misfit of a run to the experiment [m]: the RMS of its c = 0.1 front
// against the visible front over the measured times, plus the mean RMS of
// its c = 0.5 surface against each measured free surface the run reaches
// (the checks front_rms and profile_rms@t of collapse validate). NaN
// without a front check.
double calibrationMisfit(const std::vector<Check>& checks);

struct Evaluation {
    UnitPoint u;
    double misfit;
};

// Minimises f over [0, 1]^k from `start` by Nelder-Mead, with an initial
// simplex of `step` along each axis, in at most `evaluations` evaluations
// or until the points move less than 1e-3; returns them all in order. A
// non-finite f is taken as `penalty`. The same f gives the same sequence:
// a rerun replays the evaluations done so far.
std::vector<Evaluation> minimise(const std::function<double(const UnitPoint&)>& f, const UnitPoint& start,
                                 int evaluations, double step, double penalty);

}  // namespace gc
