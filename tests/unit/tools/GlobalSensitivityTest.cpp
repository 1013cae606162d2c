// The global sensitivity estimators against functions whose indices are
// known in closed form: a linear function (Morris), the Ishigami function
// and Sobol's g-function (Morris ranking, Sobol indices).
#include "common/Errors.hpp"
#include "studies/Calibration.hpp"
#include "studies/GlobalFactors.hpp"
#include "studies/MorrisScreening.hpp"
#include "studies/SobolIndices.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numeric>
#include <vector>

using namespace gc;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Ishigami and Homma (1990), a = 7, b = 0.1, on [-pi, pi]^3
double ishigami(const UnitPoint& u) {
    const double x1 = kPi * (2 * u[0] - 1), x2 = kPi * (2 * u[1] - 1), x3 = kPi * (2 * u[2] - 1);
    return std::sin(x1) + 7 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

struct Exact {
    std::vector<double> first, total;
};

Exact ishigamiIndices() {
    const double a = 7, b = 0.1, pi4 = std::pow(kPi, 4), pi8 = std::pow(kPi, 8);
    const double V = a * a / 8 + b * pi4 / 5 + b * b * pi8 / 18 + 0.5;
    const double V1 = 0.5 * std::pow(1 + b * pi4 / 5, 2), V2 = a * a / 8, V13 = 8 * b * b * pi8 / 225;
    return {{V1 / V, V2 / V, 0}, {(V1 + V13) / V, V2 / V, V13 / V}};
}

const std::vector<double> kG{0, 1, 4.5, 9, 99, 99};

// Sobol's g-function on [0, 1]^6
double gFunction(const UnitPoint& u) {
    double f = 1;
    for (std::size_t i = 0; i < kG.size(); ++i) f *= (std::abs(4 * u[i] - 2) + kG[i]) / (1 + kG[i]);
    return f;
}

Exact gIndices() {
    std::vector<double> Vi;
    for (const double a : kG) Vi.push_back(1 / (3 * (1 + a) * (1 + a)));
    double product = 1;
    for (const double v : Vi) product *= 1 + v;
    const double V = product - 1;
    Exact e;
    for (const double v : Vi) {
        e.first.push_back(v / V);
        e.total.push_back(v * (product / (1 + v)) / V);
    }
    return e;
}

std::vector<std::vector<double>> alongTrajectories(const MorrisPlan& plan,
                                                   const std::function<double(const UnitPoint&)>& f) {
    std::vector<std::vector<double>> values;
    for (const auto& trajectory : plan.trajectories) {
        values.emplace_back();
        for (const auto& x : trajectory) values.back().push_back(f(x));
    }
    return values;
}

SobolIndices sobolOf(int factors, int samples, const std::function<double(const UnitPoint&)>& f) {
    const SaltelliPlan plan = saltelliPlan(factors, samples, 7);
    std::vector<double> values;
    for (const auto& x : plan.points()) values.push_back(f(x));
    return sobolIndices(plan, values, 200, 11);
}

}  // namespace

TEST(MorrisScreening, TrajectoriesMoveOneFactorByDeltaOnTheGrid) {
    const MorrisPlan plan = morrisPlan(5, 20, 4, 1);
    EXPECT_DOUBLE_EQ(plan.delta, 2.0 / 3.0);
    ASSERT_EQ(plan.trajectories.size(), 20u);
    for (std::size_t t = 0; t < plan.trajectories.size(); ++t) {
        const auto& points = plan.trajectories[t];
        ASSERT_EQ(points.size(), 6u);
        std::vector<int> order = plan.order[t];
        std::sort(order.begin(), order.end());
        EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4})) << "each factor moves once";
        for (std::size_t j = 0; j + 1 < points.size(); ++j) {
            for (int i = 0; i < 5; ++i) {
                const double move = points[j + 1][i] - points[j][i];
                EXPECT_NEAR(std::abs(move), i == plan.order[t][j] ? plan.delta : 0, 1e-15);
                const double level = points[j + 1][i] * 3;
                EXPECT_NEAR(level, std::round(level), 1e-12) << "on the 4-level grid";
                EXPECT_GE(points[j + 1][i], 0);
                EXPECT_LE(points[j + 1][i], 1 + 1e-15);
            }
        }
    }
}

TEST(MorrisScreening, LinearFunctionHasItsSlopesAsMuStarAndNoSpread) {
    const std::vector<double> slope{3, -2, 0.5, 0};
    const MorrisPlan plan = morrisPlan(4, 10, 4, 3);
    const auto values = alongTrajectories(plan, [&](const UnitPoint& x) {
        return std::inner_product(x.begin(), x.end(), slope.begin(), 1.0);
    });
    const MorrisIndices m = morrisIndices(plan, values);
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(m.muStar[i], std::abs(slope[i]), 1e-12);
        EXPECT_NEAR(m.mu[i], slope[i], 1e-12);
        EXPECT_NEAR(m.sigma[i], 0, 1e-12);
        EXPECT_EQ(m.effects[i], 10);
    }
}

TEST(MorrisScreening, RanksTheGFunctionsFactorsByTheirImportance) {
    const MorrisPlan plan = morrisPlan(6, 60, 4, 5);
    const MorrisIndices m = morrisIndices(plan, alongTrajectories(plan, gFunction));
    // a = 0, 1, 4.5, 9, 99: importance falls with a
    for (int i = 0; i + 1 < 5; ++i) EXPECT_GT(m.muStar[i], m.muStar[i + 1]) << "factor " << i;
    EXPECT_LT(m.muStar[4], 0.02 * m.muStar[0]);
    EXPECT_GT(m.sigma[0], 0.1 * m.muStar[0]) << "the g-function's factors interact";
}

TEST(MorrisScreening, FailedRunsDropOnlyTheirEffects) {
    const MorrisPlan plan = morrisPlan(3, 4, 4, 9);
    auto values = alongTrajectories(plan, ishigami);
    values[2][1] = std::nan("");
    const MorrisIndices m = morrisIndices(plan, values);
    EXPECT_EQ(m.effects[plan.order[2][0]], 3) << "the step into the failed run";
    EXPECT_EQ(m.effects[plan.order[2][1]], 3) << "the step out of it";
    EXPECT_EQ(m.effects[plan.order[2][2]], 4);
}

TEST(SobolIndices, IshigamiFirstAndTotalIndices) {
    const Exact exact = ishigamiIndices();
    ASSERT_NEAR(exact.first[0], 0.3139, 1e-4);
    ASSERT_NEAR(exact.total[2], 0.2437, 1e-4);
    const SobolIndices s = sobolOf(3, 20000, ishigami);
    EXPECT_EQ(s.rows, 20000);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.first[i].estimate, exact.first[i], 0.02) << "S_" << i + 1;
        EXPECT_NEAR(s.total[i].estimate, exact.total[i], 0.02) << "S_T" << i + 1;
        EXPECT_LT(s.first[i].low, s.first[i].high);
        EXPECT_LT(s.first[i].high - s.first[i].low, 0.06);
    }
}

TEST(SobolIndices, GFunctionIndicesLieInTheirBootstrapIntervals) {
    const Exact exact = gIndices();
    const SobolIndices s = sobolOf(6, 4000, gFunction);
    int outside = 0;
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(s.first[i].estimate, exact.first[i], 0.04) << "S_" << i + 1;
        EXPECT_NEAR(s.total[i].estimate, exact.total[i], 0.04) << "S_T" << i + 1;
        outside += exact.first[i] < s.first[i].low || exact.first[i] > s.first[i].high;
        outside += exact.total[i] < s.total[i].low || exact.total[i] > s.total[i].high;
    }
    // 95 % intervals: of 12, at most two may miss
    EXPECT_LE(outside, 2);
    EXPECT_GT(exact.total[0], exact.first[0]) << "x1 interacts";
}

TEST(SobolIndices, FailedRunsDropTheirRow) {
    const SaltelliPlan plan = saltelliPlan(3, 50, 2);
    ASSERT_EQ(plan.points().size(), 250u);
    std::vector<double> values;
    for (const auto& x : plan.points()) values.push_back(ishigami(x));
    values[50 + 7] = std::nan("");   // B of row 7
    values[150 + 9] = std::nan("");  // A_B^2 of row 9
    EXPECT_EQ(sobolIndices(plan, values, 0, 1).rows, 48);
}

TEST(SobolIndices, ABTakesOneColumnFromB) {
    const SaltelliPlan plan = saltelliPlan(4, 8, 3);
    for (int i = 0; i < 4; ++i) {
        for (int n = 0; n < 8; ++n) {
            for (int j = 0; j < 4; ++j) {
                EXPECT_EQ(plan.AB[i][n][j], j == i ? plan.B[n][j] : plan.A[n][j]);
            }
        }
    }
}

TEST(GlobalFactors, TheLooseTableGivesThirteenFactorsWithThePapersSpans) {
    const auto paper = loadPaperValues(fs::path(GC_SOURCE_DIR) / "reference-data" / "lee-huang-paper.csv");
    const auto factors = tableFactors(paper, "loose");
    ASSERT_EQ(factors.size(), 13u);
    const Factor& K = keepFactors(factors, {"K"}).front();
    EXPECT_EQ(K.lo, 1e5);
    EXPECT_EQ(K.hi, 1e9);
    EXPECT_TRUE(K.logScale);
    EXPECT_EQ(factorValue(K, 0.5), "1e+07");
    const Factor& b = keepFactors(factors, {"b"}).front();
    EXPECT_EQ(b.lo, 1);
    EXPECT_EQ(b.hi, 3);
    EXPECT_FALSE(b.logScale);
    EXPECT_EQ(keepFactors(factors, {"tau_p"}).front().categories.size(), 4u);
    EXPECT_THROW(keepFactors(factors, {"c_o"}), InputError);
    // The dense table gives K and chi as spans "1e5..1e9"
    const auto dense = keepFactors(tableFactors(paper, "dense"), {"K", "chi"});
    EXPECT_EQ(dense[0].hi, 1e9);
    EXPECT_EQ(dense[1].lo, 1);
    EXPECT_EQ(dense[1].hi, 3.5);
}

TEST(GlobalFactors, OverridesMapTheUnitCubeOntoSpecKeys) {
    const std::vector<Factor> factors{{"1/sigma_c", 0, 2, false, {}},
                                      {"eta_1", 0.43, 0.73, false, {}},
                                      {"eta_2", 0.43, 0.82, false, {}},
                                      {"tau_p", 0, 1, false, {"c1", "rz", "engelund", "new"}}};
    EXPECT_EQ(factorOverrides(factors, {0.25, 0, 1, 0.99}),
              (std::vector<std::string>{"sigma_c=2", "eta_1=0.43", "tau_p.model=new", "eta_2=0.82"}));
    // 1/sigma_c = 0: no turbulent dispersion; eta_2 below eta_1 is raised to it
    EXPECT_EQ(factorOverrides(factors, {0, 1, 0, 0.3}),
              (std::vector<std::string>{"sigma_c=1e+30", "eta_1=0.73", "tau_p.model=rz", "eta_2=0.73"}));
}

TEST(Calibration, NelderMeadFindsTheMinimumOfAQuadraticInsideTheCube) {
    const auto f = [](const UnitPoint& u) { return std::pow(u[0] - 0.3, 2) + 4 * std::pow(u[1] - 0.7, 2); };
    const auto evaluations = minimise(f, {0.5, 0.5}, 200, 0.25, 1e3);
    ASSERT_FALSE(evaluations.empty());
    const auto best = *std::min_element(evaluations.begin(), evaluations.end(),
                                        [](const Evaluation& a, const Evaluation& b) { return a.misfit < b.misfit; });
    EXPECT_NEAR(best.u[0], 0.3, 0.01);
    EXPECT_NEAR(best.u[1], 0.7, 0.01);
    EXPECT_LE(evaluations.size(), 200u);
    // The same function replays the same points: how a rerun resumes
    const auto again = minimise(f, {0.5, 0.5}, 200, 0.25, 1e3);
    ASSERT_EQ(again.size(), evaluations.size());
    for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].u, evaluations[i].u);
}

TEST(Calibration, FailedEvaluationsCountAsThePenaltyAndTheBudgetHolds) {
    int calls = 0;
    const auto f = [&](const UnitPoint& u) { ++calls; return u[0] > 0.6 ? std::nan("") : std::abs(u[0] - 0.55); };
    const auto evaluations = minimise(f, {0.2}, 12, 0.5, 1e3);
    EXPECT_EQ(calls, 12);
    EXPECT_EQ(evaluations.size(), 12u);
    for (const auto& e : evaluations) EXPECT_EQ(e.misfit, e.u[0] > 0.6 ? 1e3 : std::abs(e.u[0] - 0.55));
}

TEST(Calibration, MisfitIsTheFrontRmsPlusTheMeanProfileRms) {
    const auto check = [](const std::string& name, double error) {
        return Check{name, "", NAN, NAN, error, "rms [m]", true, {}};
    };
    EXPECT_DOUBLE_EQ(calibrationMisfit({check("front_rms", 0.02), check("profile_rms@3", 0.004),
                                        check("profile_rms@6", 0.006), check("paper_L@0.66", 0.5)}),
                     0.025);
    EXPECT_DOUBLE_EQ(calibrationMisfit({check("front_rms", 0.02)}), 0.02);
    EXPECT_TRUE(std::isnan(calibrationMisfit({check("profile_rms@3", 0.004)})));
}

TEST(GlobalFactors, TheBaseSpecIsAPointOfTheCube) {
    const auto paper = loadPaperValues(fs::path(GC_SOURCE_DIR) / "reference-data" / "lee-huang-paper.csv");
    const auto factors = keepFactors(tableFactors(paper, "loose"), {"b", "K", "1/sigma_c"});
    const CaseSpec spec = readCaseSpec(fs::path(GC_SOURCE_DIR) / "cases" / "case2-loose.ini", {});
    const UnitPoint u = unitPointOf(factors, spec);
    EXPECT_NEAR(u[0], 0.5, 1e-12);   // b = 2 in 1 to 3
    EXPECT_NEAR(u[1], 0.75, 1e-12);  // K = 1e8 in 1e5 to 1e9, log
    EXPECT_NEAR(u[2], 0.5, 1e-12);   // 1/sigma_c = 1 in 0 to 2
    EXPECT_EQ(factorOverrides(factors, u), (std::vector<std::string>{"b=2", "K=1e+08", "sigma_c=1"}));
    EXPECT_THROW(unitPointOf(keepFactors(tableFactors(paper, "loose"), {"tau_p"}), spec), InputError);
}

TEST(GlobalFactors, ThePapersOneAtATimeRangeAndRanks) {
    const auto paper = loadPaperValues(fs::path(GC_SOURCE_DIR) / "reference-data" / "lee-huang-paper.csv");
    // Table 3: L 11.1 (base), 14.7 (b = 1), 9.4 (b = 3); K: 13.1, 6.2
    EXPECT_NEAR(paperRange(paper, "loose", "b"), 5.3, 1e-12);
    EXPECT_NEAR(paperRange(paper, "loose", "K"), 6.9, 1e-12);
    EXPECT_NEAR(paperRange(paper, "loose", "1/sigma_c"), 0.2, 1e-12);
    EXPECT_EQ(ranksOf({0.5, 2.0, NAN, 1.0}), (std::vector<int>{3, 1, 4, 2}));
}
