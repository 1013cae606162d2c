#include "studies/SobolIndices.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace gc {

namespace {

// The responses of one row: f_A, f_B and f_ABi of every factor
struct Row {
    double a, b;
    std::vector<double> ab;
};

SobolIndices estimate(const std::vector<Row>& rows, const std::vector<std::size_t>& pick, int k) {
    const double n = static_cast<double>(pick.size());
    double mean = 0;
    for (const auto j : pick) mean += (rows[j].a + rows[j].b) / (2 * n);
    double variance = 0;
    for (const auto j : pick) {
        variance += ((rows[j].a - mean) * (rows[j].a - mean) + (rows[j].b - mean) * (rows[j].b - mean)) / (2 * n - 1);
    }
    SobolIndices s;
    for (int i = 0; i < k; ++i) {
        double first = 0, total = 0;
        for (const auto j : pick) {
            const Row& r = rows[j];
            first += r.b * (r.ab[i] - r.a) / n;
            total += (r.a - r.ab[i]) * (r.a - r.ab[i]) / (2 * n);
        }
        s.first.push_back({first / variance, 0, 0});
        s.total.push_back({total / variance, 0, 0});
    }
    return s;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double at = q * (v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(at));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (at - lo) * (v[hi] - v[lo]);
}

}  // namespace

std::vector<UnitPoint> SaltelliPlan::points() const {
    std::vector<UnitPoint> all(A);
    all.insert(all.end(), B.begin(), B.end());
    for (const auto& block : AB) all.insert(all.end(), block.begin(), block.end());
    return all;
}

SaltelliPlan saltelliPlan(int factors, int samples, std::uint64_t seed) {
    if (factors < 1 || samples < 2) throw std::invalid_argument("saltelliPlan: needs factors >= 1, samples >= 2");
    SaltelliPlan plan;
    plan.factors = factors;
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int n = 0; n < samples; ++n) {
        UnitPoint a(factors), b(factors);
        for (auto& u : a) u = uniform(random);
        for (auto& u : b) u = uniform(random);
        plan.A.push_back(a);
        plan.B.push_back(b);
    }
    for (int i = 0; i < factors; ++i) {
        std::vector<UnitPoint> block(plan.A);
        for (int n = 0; n < samples; ++n) block[n][i] = plan.B[n][i];
        plan.AB.push_back(std::move(block));
    }
    return plan;
}

SobolIndices sobolIndices(const SaltelliPlan& plan, const std::vector<double>& values, int resamples,
                          std::uint64_t seed) {
    const int k = plan.factors;
    const std::size_t N = plan.A.size();
    if (values.size() != N * (k + 2)) throw std::invalid_argument("sobolIndices: one response per point of the plan");
    std::vector<Row> rows;
    for (std::size_t n = 0; n < N; ++n) {
        Row r{values[n], values[N + n], {}};
        bool finite = std::isfinite(r.a) && std::isfinite(r.b);
        for (int i = 0; i < k; ++i) {
            r.ab.push_back(values[(2 + i) * N + n]);
            finite = finite && std::isfinite(r.ab.back());
        }
        if (finite) rows.push_back(std::move(r));
    }
    if (rows.size() < 2) throw std::invalid_argument("sobolIndices: fewer than two complete rows");
    std::vector<std::size_t> all(rows.size());
    for (std::size_t j = 0; j < all.size(); ++j) all[j] = j;
    SobolIndices s = estimate(rows, all, k);
    s.rows = static_cast<int>(rows.size());

    std::mt19937_64 random(seed);
    std::uniform_int_distribution<std::size_t> pickRow(0, rows.size() - 1);
    std::vector<std::vector<double>> first(k), total(k);
    for (int b = 0; b < resamples; ++b) {
        std::vector<std::size_t> pick(rows.size());
        for (auto& j : pick) j = pickRow(random);
        const SobolIndices r = estimate(rows, pick, k);
        for (int i = 0; i < k; ++i) first[i].push_back(r.first[i].estimate), total[i].push_back(r.total[i].estimate);
    }
    for (int i = 0; i < k && resamples > 1; ++i) {
        s.first[i].low = quantile(first[i], 0.025), s.first[i].high = quantile(first[i], 0.975);
        s.total[i].low = quantile(total[i], 0.025), s.total[i].high = quantile(total[i], 0.975);
    }
    return s;
}

}  // namespace gc
