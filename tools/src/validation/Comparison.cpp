#include "validation/Comparison.hpp"

#include "diagnostics/Interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gc {

namespace {

class NormAccumulator {
public:
    void add(double difference) {
        sumSquares_ += difference * difference;
        norms_.maxAbs = std::max(norms_.maxAbs, std::abs(difference));
        ++norms_.samples;
    }
    ErrorNorms result() const {
        ErrorNorms n = norms_;
        n.rms = n.samples ? std::sqrt(sumSquares_ / n.samples) : 0.0;
        return n;
    }

private:
    double sumSquares_ = 0.0;
    ErrorNorms norms_;
};

}  // namespace

double interpolate(const std::vector<Point>& series, double x) {
    if (series.empty() || x < series.front().x || x > series.back().x) {
        throw std::out_of_range("interpolate: x outside the series");
    }
    return diagnostics::interpolateSorted(series, x, [](const Point& p) { return p.y; });
}

ErrorNorms compareProfile(const std::vector<Point>& measured,
                          const std::vector<diagnostics::ProfilePoint>& simulated) {
    NormAccumulator acc;
    for (const auto& p : measured) acc.add(diagnostics::profileHeightAt(simulated, p.x) - p.y);
    return acc.result();
}

ErrorNorms compareTimeSeries(const std::vector<Point>& measured,
                             const std::vector<Point>& simulated) {
    NormAccumulator acc;
    if (simulated.empty()) return acc.result();
    for (const auto& p : measured) {
        if (p.x < simulated.front().x || p.x > simulated.back().x) continue;
        acc.add(interpolate(simulated, p.x) - p.y);
    }
    return acc.result();
}

}  // namespace gc
