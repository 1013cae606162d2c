// The rest of a deposit's fronts over a trailing window.
#include "diagnostics/FrontRest.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace dg = gc::diagnostics;

namespace {

constexpr double kStep = 0.01;  // [s] between samples, the specs' diagnostics

// Feeds front(t) every kStep from t0 to t1 and returns the first time at
// which the deposit is at rest (-1: never)
template <class Front>
double firstRest(dg::FrontRest& rest, double t0, double t1, Front front) {
    for (int n = 0; t0 + n * kStep <= t1 + 1e-12; ++n) {
        const double t = t0 + n * kStep;
        if (rest.add(t, {front(t), 0.5 * front(t)})) return t;
    }
    return -1;
}

}  // namespace

TEST(FrontRest, AFrontThatStopsIsAtRestOneWindowLater) {
    dg::FrontRest rest({2.0, 1e-3});
    // Runs out at 1 cm/s to 0.12 m at 6 s, then stands: at rest once the
    // window holds no more than its last 0.1 s of motion (1 mm)
    const double at = firstRest(rest, 0.0, 20.0, [](double t) { return 0.06 + 0.01 * std::min(t, 6.0); });
    EXPECT_GT(at, 7.895);
    EXPECT_LT(at, 7.915);
}

TEST(FrontRest, AFrontCreepingFasterThanTheDistanceOverTheWindowNeverRests) {
    dg::FrontRest rest({2.0, 1e-3});
    // 0.6 mm/s: 1.2 mm over the window; 0.4 mm/s (0.8 mm) is at rest
    EXPECT_EQ(firstRest(rest, 0.0, 20.0, [](double t) { return 0.1 + 6e-4 * t; }), -1);
    dg::FrontRest slower({2.0, 1e-3});
    EXPECT_NEAR(firstRest(slower, 0.0, 20.0, [](double t) { return 0.1 + 4e-4 * t; }), 2.0, 1e-9);
}

TEST(FrontRest, EveryFrontMustStand) {
    dg::FrontRest rest({1.0, 1e-3});
    for (int n = 0; n <= 300; ++n) {
        const double t = n * kStep;
        // The first front stands; the second moves 1 cm a second
        EXPECT_FALSE(rest.add(t, {0.12, 0.12 + 0.01 * t})) << "t = " << t;
    }
}

TEST(FrontRest, OffWithoutAWindow) {
    dg::FrontRest rest({0.0, 1e-3});
    EXPECT_EQ(firstRest(rest, 0.0, 5.0, [](double) { return 0.1; }), -1);
}
