// Morris's elementary-effects screening (Morris 1991) with Campolongo et
// al.'s (2007) mu*: r trajectories through a p-level grid of the unit
// hypercube, each moving one factor at a time by Delta = p / (2 (p - 1)).
// Per factor: mu* = mean |EE|, mu = mean EE, sigma = standard deviation of
// EE (interaction or non-linearity), over the trajectories whose two runs
// both finished.
#pragma once

#include <cstdint>
#include <vector>

namespace gc {

using UnitPoint = std::vector<double>;  // a point of [0, 1]^k

struct MorrisPlan {
    int levels = 4;
    double delta = 2.0 / 3.0;
    // trajectories[t][j]: the j-th of its k + 1 points; point j + 1 differs
    // from point j in factor order[t][j] only
    std::vector<std::vector<UnitPoint>> trajectories;
    std::vector<std::vector<int>> order;
};

// r trajectories in k factors on a grid of `levels` (even, >= 2) levels,
// reproducible from seed.
MorrisPlan morrisPlan(int factors, int trajectories, int levels, std::uint64_t seed);

struct MorrisIndices {
    std::vector<double> muStar, mu, sigma;
    std::vector<int> effects;  // elementary effects per factor that entered (finite runs)
};

// The indices from the responses values[t][j] at the plan's points (NaN:
// the run failed; the effects that need it are left out).
MorrisIndices morrisIndices(const MorrisPlan& plan, const std::vector<std::vector<double>>& values);

}  // namespace gc
