#include "studies/MorrisScreening.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace gc {

MorrisPlan morrisPlan(int factors, int trajectories, int levels, std::uint64_t seed) {
    if (factors < 1 || trajectories < 1 || levels < 2 || levels % 2 != 0) {
        throw std::invalid_argument("morrisPlan: needs factors >= 1, trajectories >= 1, even levels >= 2");
    }
    MorrisPlan plan;
    plan.levels = levels;
    plan.delta = levels / (2.0 * (levels - 1));
    std::mt19937_64 random(seed);
    // A start on the grid from which +Delta stays inside: levels/2 choices
    std::uniform_int_distribution<int> start(0, levels / 2 - 1);
    std::bernoulli_distribution down(0.5);
    for (int t = 0; t < trajectories; ++t) {
        UnitPoint x(factors);
        std::vector<double> step(factors);
        for (int i = 0; i < factors; ++i) {
            const double low = start(random) / static_cast<double>(levels - 1);
            const bool fromTop = down(random);
            x[i] = fromTop ? low + plan.delta : low;
            step[i] = fromTop ? -plan.delta : plan.delta;
        }
        std::vector<int> order(factors);
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), random);
        std::vector<UnitPoint> points{x};
        for (const int i : order) {
            x[i] += step[i];
            points.push_back(x);
        }
        plan.trajectories.push_back(std::move(points));
        plan.order.push_back(std::move(order));
    }
    return plan;
}

MorrisIndices morrisIndices(const MorrisPlan& plan, const std::vector<std::vector<double>>& values) {
    if (values.size() != plan.trajectories.size()) {
        throw std::invalid_argument("morrisIndices: one row of responses per trajectory");
    }
    const std::size_t k = plan.order.empty() ? 0 : plan.order.front().size();
    std::vector<std::vector<double>> effects(k);
    for (std::size_t t = 0; t < values.size(); ++t) {
        if (values[t].size() != k + 1) throw std::invalid_argument("morrisIndices: k + 1 responses per trajectory");
        for (std::size_t j = 0; j < k; ++j) {
            const int i = plan.order[t][j];
            const double dx = plan.trajectories[t][j + 1][i] - plan.trajectories[t][j][i];
            const double effect = (values[t][j + 1] - values[t][j]) / dx;
            if (std::isfinite(effect)) effects[i].push_back(effect);
        }
    }
    MorrisIndices out;
    for (const auto& e : effects) {
        const double n = static_cast<double>(e.size());
        const double nan = std::nan("");
        double mean = 0, absMean = 0;
        for (const double v : e) mean += v / n, absMean += std::abs(v) / n;
        double var = 0;
        for (const double v : e) var += (v - mean) * (v - mean);
        out.mu.push_back(e.empty() ? nan : mean);
        out.muStar.push_back(e.empty() ? nan : absMean);
        out.sigma.push_back(e.size() < 2 ? nan : std::sqrt(var / (n - 1)));
        out.effects.push_back(static_cast<int>(e.size()));
    }
    return out;
}

}  // namespace gc
