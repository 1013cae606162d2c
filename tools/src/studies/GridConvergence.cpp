#include "studies/GridConvergence.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>

namespace gc {

namespace {

// eps32/eps21 of phi = phi0 + C h^p on the grids h1 < h2 < h3 (r21 = h2/h1,
// r32 = h3/h2); it rises with p from ln(r32)/ln(r21) at p -> 0.
double changeRatio(double p, double r21, double r32) {
    return std::pow(r21, p) * (std::pow(r32, p) - 1) / (std::pow(r21, p) - 1);
}

// The p > 0 at which changeRatio equals `target` (> its p -> 0 limit).
double observedOrder(double target, double r21, double r32) {
    double lo = 1e-6, hi = 50;
    if (changeRatio(hi, r21, r32) <= target) return hi;
    for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
        const double mid = 0.5 * (lo + hi);
        (changeRatio(mid, r21, r32) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

GridEstimate gridEstimate(const std::vector<double>& cellSizes, const std::vector<double>& phi) {
    if (cellSizes.size() != phi.size() || cellSizes.size() < 3) {
        throw InputError(fmt::format("a grid estimate needs three grids or more ({} given)", cellSizes.size()));
    }
    std::vector<std::size_t> order(cellSizes.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return cellSizes[a] < cellSizes[b]; });
    const double h1 = cellSizes[order[0]], h2 = cellSizes[order[1]], h3 = cellSizes[order[2]];
    if (!(h1 > 0) || h2 == h1 || h3 == h2) {
        throw InputError(fmt::format("grid sizes must be positive and all different ({:g}, {:g}, {:g})", h1, h2, h3));
    }
    const double phi1 = phi[order[0]], phi2 = phi[order[1]], phi3 = phi[order[2]];
    const double eps21 = phi2 - phi1, eps32 = phi3 - phi2;
    GridEstimate e;
    if (eps21 == 0) {
        e.extrapolated = phi1;
        return e;
    }
    const double r21 = h2 / h1, r32 = h3 / h2;
    const double target = eps32 / eps21;
    if (target < 0) {
        e.convergence = Convergence::Oscillatory;
    } else if (target <= std::log(r32) / std::log(r21)) {
        e.convergence = Convergence::Diverging;
    } else {
        e.convergence = Convergence::Monotone;
        e.order = observedOrder(target, r21, r32);
        const double rp = std::pow(r21, e.order);
        e.extrapolated = (rp * phi1 - phi2) / (rp - 1);
        e.gciFine = phi1 != 0 ? 1.25 * std::abs(eps21 / phi1) / (rp - 1)
                              : std::numeric_limits<double>::quiet_NaN();
    }
    return e;
}

std::string toString(Convergence c) {
    switch (c) {
        case Convergence::Monotone: return "monotone";
        case Convergence::Oscillatory: return "oscillatory";
        case Convergence::Diverging: return "diverging";
        case Convergence::Unchanged: return "unchanged";
    }
    return "?";
}

bool inAsymptoticRange(const GridEstimate& e) {
    return e.convergence == Convergence::Monotone && e.order >= kLeastAsymptoticOrder;
}

double replicateSpread(const std::vector<double>& values) {
    std::vector<double> finished;
    std::copy_if(values.begin(), values.end(), std::back_inserter(finished),
                 [](double v) { return !std::isnan(v); });
    if (finished.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    const auto [lo, hi] = std::minmax_element(finished.begin(), finished.end());
    return *hi - *lo;
}

void requireWholeColumn(const CaseSpec& spec, const std::string& where) {
    const auto& g = spec.geometry;
    if (!isMultiple(g.columnWidth, spec.cellSize) || !isMultiple(g.columnHeight, spec.cellSize)) {
        throw InputError(fmt::format(
            "{}: mesh.cell_size = {:g} does not tile the column ({:g} x {:g} m): a grid study "
            "needs cell sizes dividing geometry.column_width and geometry.column_height, so that "
            "every grid starts from the same volume of grains",
            where, spec.cellSize, g.columnWidth, g.columnHeight));
    }
}

}  // namespace gc
