// The Launder-Sharma damping functions and the particle terms of Eqs.
// (5)-(7) at hand-computed points and in their limits.
#include "closures/SolidStress.hpp"
#include "closures/Turbulence.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>

using namespace gc::closures;

TEST(Turbulence, LaunderSharmaDampingLimits) {
    EXPECT_DOUBLE_EQ(launderSharmaFmu(0), std::exp(-3.4));   // wall limit
    EXPECT_NEAR(launderSharmaFmu(1e6), 1.0, 1e-7);            // high Reynolds number
    EXPECT_NEAR(launderSharmaFmu(50), std::exp(-3.4 / 4), 1e-15);
    EXPECT_DOUBLE_EQ(launderSharmaF2(0), 0.7);
    EXPECT_DOUBLE_EQ(launderSharmaF2(10), 1.0 - 0.3 * std::exp(-100.0));
}

TEST(Turbulence, EddyViscosityAtAHandPoint) {
    // k = 1e-2, epsilon = 1e-2, nu = 1.2e-5: R_t = 833.3, f_mu = exp(-3.4/17.67^2)
    const double Rt = 1e-4 / (1.2e-5 * 1e-2);
    EXPECT_NEAR(turbulenceReynolds(1e-2, 1e-2, 1.2e-5), Rt, 1e-9);
    const double fmu = std::exp(-3.4 / std::pow(1 + Rt / 50, 2));
    EXPECT_NEAR(eddyViscosity(1e-2, 1e-2, 1.2e-5), 0.09 * fmu * 1e-4 / 1e-2, 1e-15);
    EXPECT_EQ(eddyViscosity(1e-2, 0, 1.2e-5), 0.0);
    EXPECT_EQ(turbulenceReynolds(1e-2, 0, 1.2e-5), 0.0);
}

TEST(Turbulence, ParticleDampingFollowsEq5) {
    // 2 rho_s c (1 - alpha) / (tau_p rho_f (1 - c))
    EXPECT_NEAR(particleDampingRate(0.02, 1e-3, 0.9, 2500, 1010),
                2 * 2500 * 0.02 * 0.1 / (1e-3 * 1010 * 0.98), 1e-9);
    EXPECT_EQ(particleDampingRate(0.0, 1e-3, 0.5, 2500, 1010), 0.0);
    // alpha -> 1 (grains follow the eddies, tau_p << tau_l): no damping
    const double alpha = turbulenceCorrelation(1e-9, 1.0, 1e-3, 1e30);
    EXPECT_NEAR(particleDampingRate(0.1, 1e-9, alpha, 2500, 1010),
                2 * 2500 * 0.1 / (1010 * 0.9) / 165.0, 1e-6);
}

TEST(Turbulence, CorrelationWithoutGrainsDoesNotOverflow) {
    // Eq. (24) at c = 0 gives a tau_p near 1e305 (no drag); the solver runs
    // with overflow trapping, so alpha must come out without an overflow.
    std::feclearexcept(FE_ALL_EXCEPT);
    const double alpha = turbulenceCorrelation(4.6e305, 1e-8, 1e-5, 1e30);
    EXPECT_FALSE(std::fetestexcept(FE_OVERFLOW | FE_INVALID | FE_DIVBYZERO));
    EXPECT_GE(alpha, 0.0);
    EXPECT_LT(alpha, 1e-300);
    EXPECT_EQ(turbulenceCorrelation(1e-3, 1.0, 0.0, 1e300), 1e300 / (1e300 + 1e-3));
}
