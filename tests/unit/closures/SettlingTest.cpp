// Settling of one grain, Eqs. (19)-(22), against values computed by hand.
#include "closures/ResponseTime.hpp"
#include "closures/Settling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;

TEST(DragCoefficient, MatchesEq22AtHandPoints) {
    EXPECT_DOUBLE_EQ(cl::dragCoefficient(1.0), 24.0 + 3.0 + 0.4);
    EXPECT_DOUBLE_EQ(cl::dragCoefficient(4.0), 6.0 + 2.0 + 0.4);
    EXPECT_THROW(cl::dragCoefficient(0.0), std::domain_error);
}

TEST(TerminalVelocity, SatisfiesEq21AtItsOwnReynoldsNumber) {
    const cl::Material m;  // Case 2: water-Ucon, glass beads
    const double ws = cl::terminalVelocity(m);
    const double Cd = cl::dragCoefficient(ws * m.d / m.nuF);
    const double rhs = std::sqrt(4.0 * m.d * m.g / (3.0 * Cd) * (m.rhoS - m.rhoF) / m.rhoF);
    EXPECT_NEAR(ws, rhs, 1e-12 * ws);
    // Fixed-point iteration of Eq. (21)-(22) done separately: 3.34644 mm/s.
    EXPECT_NEAR(ws, 3.3464387e-3, 1e-9);
    EXPECT_NEAR(cl::settlingReynolds(m), 0.0627457, 1e-6);
}

TEST(TerminalVelocity, TendsToStokesForTinyGrains) {
    cl::Material m;
    m.d = 1e-6;
    const double stokes = m.g * (m.rhoS - m.rhoF) / m.rhoF * m.d * m.d / (18.0 * m.nuF);
    EXPECT_NEAR(cl::terminalVelocity(m) / stokes, 1.0, 1e-3);
    EXPECT_LT(cl::terminalVelocity(m), stokes);
}

TEST(TerminalVelocity, DryCaseIsFast) {
    cl::Material dry;  // Case 1: rho_f = 1, nu_f = 1e-5
    dry.rhoF = 1.0;
    dry.nuF = 1e-5;
    EXPECT_NEAR(cl::terminalVelocity(dry), 2.0981080, 1e-6);
}

TEST(TerminalVelocity, RejectsGrainsLighterThanFluid) {
    cl::Material m;
    m.rhoS = 900.0;
    EXPECT_THROW(cl::terminalVelocity(m), cl::ParameterError);
}

TEST(ResponseTime, Eq23IsEq18WithEq19AndEq21) {
    // Eq. (23) was derived from Eqs. (18)-(22) at Re_p = Re_s; recombine them
    // independently (with the sign of Eq. (18) taken so that tau_p > 0).
    const cl::Material m;
    const double ws = cl::terminalVelocity(m);
    const double Res = ws * m.d / m.nuF;
    for (double c : {0.0, 0.1, 0.3, 0.5}) {
        const double w = cl::hinderedVelocity(ws, c, 4.65);
        const double eq18 = m.rhoS / (m.rhoS - m.rhoF) * w / (std::pow(1.0 - c, 2) * m.g);
        const double eq23 = cl::tauPStarRichardsonZaki(c, Res, 4.65) * m.responseTimeScale();
        EXPECT_NEAR(eq23 / eq18, 1.0, 1e-10) << "c = " << c;
    }
}

TEST(RichardsonZakiExponent, BranchesOfEq20) {
    EXPECT_DOUBLE_EQ(cl::richardsonZakiExponent(0.0), 4.65);
    EXPECT_DOUBLE_EQ(cl::richardsonZakiExponent(0.19), 4.65);
    EXPECT_DOUBLE_EQ(cl::richardsonZakiExponent(1.0), 4.4);
    EXPECT_DOUBLE_EQ(cl::richardsonZakiExponent(600.0), 2.4);
    EXPECT_NEAR(cl::richardsonZakiExponent(100.0), 4.4 * std::pow(100.0, -0.1), 1e-12);
}

TEST(RichardsonZakiExponent, NearlyContinuousAtBranchJoints) {
    // The reason for reading Eq. (20)'s middle exponent as -0.03 (see docs/physics.md).
    EXPECT_NEAR(cl::richardsonZakiExponent(0.2), 4.65, 0.05);
    EXPECT_NEAR(cl::richardsonZakiExponent(0.999999), 4.4, 1e-5);
    EXPECT_NEAR(cl::richardsonZakiExponent(499.999), 2.4, 0.05);
}
