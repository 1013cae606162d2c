// The validation arithmetic on cases with known answers.
#include "validation/Comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>

TEST(Comparison, ProfileErrorOfAShiftedSurfaceIsTheShift) {
    const std::vector<gc::diagnostics::ProfilePoint> sim{{0.0, 0.05}, {0.1, 0.03}, {0.2, 0.01}};
    std::vector<gc::Point> measured;
    for (double x : {0.0, 0.05, 0.12, 0.2}) {
        measured.push_back({x, gc::diagnostics::profileHeightAt(sim, x) + 0.002});
    }
    const auto e = gc::compareProfile(measured, sim);
    EXPECT_EQ(e.samples, 4);
    EXPECT_NEAR(e.rms, 0.002, 1e-15);
    EXPECT_NEAR(e.maxAbs, 0.002, 1e-15);
}

TEST(Comparison, MeasuredDepositBeyondTheSimulatedOneCountsInFull) {
    const std::vector<gc::diagnostics::ProfilePoint> sim{{0.0, 0.01}, {0.1, 0.01}};
    const std::vector<gc::Point> measured{{0.05, 0.01}, {0.15, 0.004}};
    const auto e = gc::compareProfile(measured, sim);
    EXPECT_NEAR(e.maxAbs, 0.004, 1e-15);
    EXPECT_NEAR(e.rms, std::sqrt(0.004 * 0.004 / 2), 1e-15);
}

TEST(Comparison, TimeSeriesUsesOnlyTimesInsideTheRun) {
    const std::vector<gc::Point> simulated{{0.0, 0.06}, {1.0, 0.16}};  // L(t) = 0.06 + 0.1 t
    const std::vector<gc::Point> measured{{0.5, 0.12}, {1.0, 0.16}, {2.0, 0.3}};
    const auto e = gc::compareTimeSeries(measured, simulated);
    EXPECT_EQ(e.samples, 2);
    EXPECT_NEAR(e.maxAbs, 0.01, 1e-15);
    EXPECT_NEAR(e.rms, std::sqrt(0.01 * 0.01 / 2), 1e-15);
}

TEST(Comparison, InterpolateRejectsPointsOutside) {
    const std::vector<gc::Point> s{{0, 0}, {1, 2}};
    EXPECT_DOUBLE_EQ(gc::interpolate(s, 0.25), 0.5);
    EXPECT_THROW(gc::interpolate(s, 1.5), std::out_of_range);
}
