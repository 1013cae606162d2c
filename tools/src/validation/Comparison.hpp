// Error norms between measurements and a run: the arithmetic of
// `collapse validate`.
#pragma once

#include "diagnostics/ContourMetrics.hpp"
#include "validation/Experiments.hpp"

#include <vector>

namespace gc {

struct ErrorNorms {
    double rms = 0.0;     // root mean square of (simulated - measured)
    double maxAbs = 0.0;  // largest |simulated - measured|
    int samples = 0;      // measured points compared
};

// Linear interpolation in a series sorted by x; throws outside its range.
double interpolate(const std::vector<Point>& series, double x);

// Measured free surface (x, h) against a simulated profile h(x) (0 where the
// simulation has no deposit): every measured point counts.
ErrorNorms compareProfile(const std::vector<Point>& measured,
                          const std::vector<diagnostics::ProfilePoint>& simulated);

// Measured (t, value) against a simulated time series, at the measured times
// that fall inside the simulated time range.
ErrorNorms compareTimeSeries(const std::vector<Point>& measured,
                             const std::vector<Point>& simulated);

}  // namespace gc
