// Particle response time, Eqs. (23)-(28) and (C.1).
#include "closures/ResponseTime.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;

namespace {
const cl::ResponseTimeParameters kDefaults;  // n 4.65, a_E 5000, b_E 3.6, c_m 0.55
}

TEST(ResponseTime, RichardsonZakiAtHandPoint) {
    // (1 - 0.01)^2.65 / (18 + (4.5 / (1 + sqrt 0.1) + 0.3) 0.1)
    EXPECT_NEAR(cl::tauPStarRichardsonZaki(0.01, 0.1, 4.65), 0.0530004456, 1e-9);
    EXPECT_NEAR(cl::settlingDragDenominator(0.1), 18.3718861170, 1e-9);
}

TEST(ResponseTime, EngelundMatchesPaperAtLowConcentration) {
    // Sect. 2.3.4: "at c = 0.01, the Engelund model gives tau_p* = 1.16" (Re_p = 0.1)
    EXPECT_NEAR(cl::tauPStarEngelund(0.01, 0.1, 5000, 3.6), 1.16, 0.005);
    EXPECT_NEAR(cl::tauPStarEngelund(0.56, 0.1, 5000, 3.6), 6.376087e-4, 1e-9);
}

TEST(ResponseTime, CamenenAtHandPoint) {
    // 0.7^1.65 (1 - 0.3/0.55)^0.55 / (18 + (4.5/2 + 0.3))
    EXPECT_NEAR(cl::tauPStarCamenen(0.3, 1.0, kDefaults), 0.0175092468, 1e-9);
    EXPECT_DOUBLE_EQ(cl::tauPStarCamenen(0.55, 1.0, kDefaults), 0.0);
    EXPECT_DOUBLE_EQ(cl::tauPStarCamenen(0.57, 1.0, kDefaults), 0.0);
}

TEST(ResponseTime, NewModelTendsToRichardsonZakiAsCVanishes) {
    for (double Re : {0.01, 0.1, 1.0}) {
        const double rz = cl::tauPStarRichardsonZaki(1e-7, Re, kDefaults.n);
        EXPECT_NEAR(cl::tauPStarLeeHuang(1e-7, Re, kDefaults) / rz, 1.0, 1e-5);
    }
}

TEST(ResponseTime, RichardsonZakiAndEngelundCrossNearPaperValue) {
    // Sect. 2.3.4: Engelund is the larger below c = 0.064, the smaller above.
    const double Re = 0.1;
    const auto engelundMinusRz = [&](double c) {
        return cl::tauPStarEngelund(c, Re, 5000, 3.6) - cl::tauPStarRichardsonZaki(c, Re, 4.65);
    };
    EXPECT_GT(engelundMinusRz(0.06), 0.0);
    EXPECT_LT(engelundMinusRz(0.07), 0.0);
    for (double c = 0.07; c < 0.6; c += 0.01) EXPECT_LT(engelundMinusRz(c), 0.0) << c;
}

TEST(CriticalConcentration, RootsSatisfyEq28) {
    for (double Re : {0.1, 1.0, 5.0, 9.0}) {
        for (double cr : cl::criticalConcentrations(Re, kDefaults)) {
            const double lhs = cl::tauPStarCamenen(cr, Re, kDefaults);
            const double rhs = cl::tauPStarEngelund(cr, Re, kDefaults.aE, kDefaults.bE);
            EXPECT_NEAR(lhs / rhs, 1.0, 1e-8) << "Re_p = " << Re << ", c_r = " << cr;
        }
    }
}

TEST(CriticalConcentration, TwoRootsBelowRe8AndOneAbove) {
    // Appendix C reads "two solutions when Re_p < 8.2, one for Re_p > 8.1" off
    // Fig. C.1. Exactly, the lower root reaches c ~ 0.017 at Re_p = 8.391,
    // where Eq. (28) starts to hold at c = 0 as well (18 + (4.5 / (1 + sqrt
    // Re) + 0.3) Re = b_E Re, by hand); a pair of small roots then exists
    // until they merge near Re_p = 8.55, leaving the upper root alone.
    EXPECT_EQ(cl::criticalConcentrations(0.1, kDefaults).size(), 2u);
    EXPECT_EQ(cl::criticalConcentrations(8.0, kDefaults).size(), 2u);
    EXPECT_EQ(cl::criticalConcentrations(8.38, kDefaults).size(), 2u);
    EXPECT_EQ(cl::criticalConcentrations(8.45, kDefaults).size(), 3u);
    EXPECT_EQ(cl::criticalConcentrations(8.6, kDefaults).size(), 1u);
    EXPECT_EQ(cl::criticalConcentrations(10.0, kDefaults).size(), 1u);
}

TEST(CriticalConcentration, IsTheUpperRootAndWeaklyDependentOnRe) {
    // Fig. C.1: the upper curve sits just below c_m = 0.55 over 0.1 < Re_p < 10.
    for (double Re : {0.1, 1.0, 8.0, 10.0}) {
        const auto roots = cl::criticalConcentrations(Re, kDefaults);
        const double cr = cl::criticalConcentration(Re, kDefaults);
        EXPECT_NEAR(cr, roots.back(), 1e-12);
        EXPECT_GT(cr, 0.54);
        EXPECT_LT(cr, 0.55);
    }
}

TEST(CriticalConcentration, ThrowsWithoutRoot) {
    cl::ResponseTimeParameters p = kDefaults;
    p.aE = 1e-3;  // Engelund larger than Eq. (26) everywhere
    p.bE = 1e-3;
    EXPECT_THROW(cl::criticalConcentration(0.1, p), std::domain_error);
}

TEST(ResponseTime, NewModelIsContinuousAtCriticalConcentration) {
    for (double Re : {0.1, 1.0, 5.0}) {
        const double cr = cl::criticalConcentration(Re, kDefaults);
        const double below = cl::tauPStarLeeHuang(cr - 1e-9, Re, kDefaults);
        const double above = cl::tauPStarLeeHuang(cr + 1e-9, Re, kDefaults);
        EXPECT_NEAR(below / above, 1.0, 1e-4) << "Re_p = " << Re;
    }
}

TEST(ResponseTime, PiecewiseFormEqualsEq27WhereAppendixCSaysSo) {
    // (C.1) replaces the c_r search by max() above c = 0.5; it is exact while
    // the lower root of Eq. (28) lies below 0.5 and c_r above (0.1 < Re_p < 8).
    for (double Re : {0.1, 0.5, 1.0, 3.0, 7.0}) {
        for (double c = 0.0; c < 0.6; c += 0.0025) {
            EXPECT_NEAR(cl::tauPStarPiecewise(c, Re, kDefaults),
                        cl::tauPStarLeeHuang(c, Re, kDefaults),
                        1e-12 * cl::tauPStarLeeHuang(c, Re, kDefaults))
                << "c = " << c << ", Re_p = " << Re;
        }
    }
}

TEST(ResponseTime, DecreasesWithConcentrationAndReynolds) {
    for (auto model : {cl::ResponseTimeModel::RichardsonZaki, cl::ResponseTimeModel::Engelund,
                       cl::ResponseTimeModel::LeeHuang, cl::ResponseTimeModel::LeeHuangPiecewise}) {
        double previous = cl::tauPStar(model, 0.001, 0.1, kDefaults);
        for (double c = 0.01; c < 0.6; c += 0.01) {
            const double value = cl::tauPStar(model, c, 0.1, kDefaults);
            EXPECT_LT(value, previous) << cl::toString(model) << " c = " << c;
            EXPECT_GT(cl::tauPStar(model, c, 1.0, kDefaults), 0.0);
            EXPECT_LT(cl::tauPStar(model, c, 1.0, kDefaults), value);
            previous = value;
        }
    }
}

TEST(ResponseTime, NewModelDropsBelowRichardsonZakiNearCo) {
    // Sect. 2.3.4: "drops dramatically from that by RZ model when c is close to 0.55"
    const double ratio = cl::tauPStarLeeHuang(0.545, 0.1, kDefaults)
                         / cl::tauPStarRichardsonZaki(0.545, 0.1, kDefaults.n);
    EXPECT_LT(ratio, 0.2);
}

TEST(ResponseTime, DimensionalScale) {
    const cl::Material m;
    const double star = cl::tauPStar(cl::ResponseTimeModel::Engelund, 0.5, 0.0, kDefaults);
    EXPECT_NEAR(cl::responseTime(cl::ResponseTimeModel::Engelund, 0.5, 0.0, kDefaults, m),
                star * 2500.0 * 225e-6 * 225e-6 / (1010.0 * 1.2e-5), 1e-15);
}

TEST(ResponseTime, ModelNamesRoundTrip) {
    for (const auto& name : cl::responseTimeModelNames()) {
        EXPECT_EQ(cl::toString(cl::parseResponseTimeModel(name)), name);
    }
    EXPECT_THROW(cl::parseResponseTimeModel("stokes"), std::invalid_argument);
}

TEST(ResponseTime, EngelundStaysFiniteWithoutSolidAndFlow) {
    const double value = cl::tauPStarEngelund(0.0, 0.0, 5000, 3.6);
    EXPECT_TRUE(std::isfinite(value));
    EXPECT_GT(value, 1e300);
}
