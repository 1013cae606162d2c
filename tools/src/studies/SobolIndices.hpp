// Variance-based (Sobol) indices by Saltelli's scheme (Saltelli et al.
// 2010): two base samples A and B of N points in [0, 1]^k and, per factor
// i, A with its column i taken from B (A_B^i): N (k + 2) runs. First-order
// S_i = mean(f_B (f_ABi - f_A)) / V (Saltelli 2010), total S_Ti =
// mean((f_A - f_ABi)^2) / (2 V) (Jansen 1999), V the variance of f over A
// and B. Confidence intervals by bootstrap over the N rows.
//
// The base samples are pseudo-random (seeded, reproducible): a
// low-discrepancy sequence converges faster, but Halton's is correlated
// across dimensions at the few tens of samples a campaign affords, and
// with independent rows the bootstrap's intervals mean what they say.
#pragma once

#include "studies/MorrisScreening.hpp"

#include <cstdint>
#include <vector>

namespace gc {

struct SaltelliPlan {
    int factors = 0;
    std::vector<UnitPoint> A, B;
    std::vector<std::vector<UnitPoint>> AB;  // AB[i][n]: A[n] with factor i from B[n]

    // Every point in run order: A, B, then AB[0], ..., AB[k-1]
    std::vector<UnitPoint> points() const;
};

SaltelliPlan saltelliPlan(int factors, int samples, std::uint64_t seed);

struct Interval {
    double estimate = 0, low = 0, high = 0;  // low, high: the bootstrap's 2.5 and 97.5 % quantiles
};

struct SobolIndices {
    std::vector<Interval> first, total;
    int rows = 0;  // the rows of the plan whose k + 2 runs all finished
};

// The indices from the responses at plan.points(), in that order (NaN: the
// run failed; its row is left out), with `resamples` bootstrap resamples.
SobolIndices sobolIndices(const SaltelliPlan& plan, const std::vector<double>& values, int resamples,
                          std::uint64_t seed);

}  // namespace gc
