// Solid pressure and rheology, Eqs. (7), (11)-(17).
#include "closures/SolidStress.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;

namespace {
const cl::ModelParameters kTable1;
const cl::Material kCase2;
}  // namespace

TEST(ElasticPressure, VanishesAtAndBelowCo) {
    EXPECT_DOUBLE_EQ(cl::elasticPressure(0.3, kTable1), 0.0);
    EXPECT_DOUBLE_EQ(cl::elasticPressure(0.55, kTable1), 0.0);
    EXPECT_DOUBLE_EQ(cl::elasticPressureDerivative(0.54, kTable1), 0.0);
}

TEST(ElasticPressure, DenseColumnValue) {
    // c = 0.58: K 0.03^1.5 (1 + sin(pi/3 - pi/2)) = 1e8 * 0.0051962 * 0.5
    EXPECT_NEAR(cl::elasticPressure(0.58, kTable1), 259807.6211, 1e-3);
    // At c_rcp the bracket of Eq. (13) reaches 2.
    EXPECT_NEAR(cl::elasticPressure(0.64, kTable1), 2.0 * 1e8 * std::pow(0.09, 1.5), 1e-6);
}

TEST(ElasticPressure, LooseColumnCannotCarryItsWeight) {
    // Sect. 4.3: at c_i = 0.553 p_se is far below the buoyant weight of the
    // 4.8 cm column, c (rho_s - rho_f) g H ~ 388 Pa: contractancy follows.
    const double weight = 0.553 * (2500.0 - 1010.0) * 9.81 * 0.048;
    EXPECT_LT(cl::elasticPressure(0.553, kTable1), 0.25 * weight);
    EXPECT_GT(cl::elasticPressure(0.58, kTable1), 100.0 * weight);
}

TEST(ElasticPressure, IncreasesUpToRandomClosePacking) {
    double previous = 0.0;
    for (double c = 0.551; c <= 0.64; c += 0.001) {
        const double p = cl::elasticPressure(c, kTable1);
        EXPECT_GT(p, previous) << c;
        previous = p;
    }
}

TEST(ElasticPressure, DerivativeMatchesFiniteDifference) {
    for (double c : {0.552, 0.56, 0.58, 0.6}) {
        const double h = 1e-7;
        const double fd =
            (cl::elasticPressure(c + h, kTable1) - cl::elasticPressure(c - h, kTable1)) / (2 * h);
        EXPECT_NEAR(cl::elasticPressureDerivative(c, kTable1) / fd, 1.0, 1e-6) << c;
    }
}

TEST(ElasticConcentration, InvertsEq13) {
    // The dense column's hand value above, backwards
    EXPECT_NEAR(cl::elasticConcentration(259807.6211, kTable1), 0.58, 1e-10);  // the value to 1e-4 Pa
    // The load under 1 mm of a dry pile, rho_s g 1e-3 = 24.5 Pa: to leading
    // order in x = c - c_o, K x^1.5 (pi x / 0.09)^2 / 2 = 24.5 Pa, x = 2.07e-3
    const double c = cl::elasticConcentration(24.525, kTable1);
    EXPECT_NEAR(c - 0.55, 2.07e-3, 0.01e-3);
    EXPECT_NEAR(cl::elasticPressure(c, kTable1), 24.525, 1e-9);
    for (double ci : {0.5501, 0.553, 0.56, 0.6, 0.639}) {
        EXPECT_NEAR(cl::elasticConcentration(cl::elasticPressure(ci, kTable1), kTable1), ci, 1e-12)
            << ci;
    }
    EXPECT_DOUBLE_EQ(cl::elasticConcentration(0.0, kTable1), 0.55);
    EXPECT_DOUBLE_EQ(cl::elasticConcentration(-1.0, kTable1), 0.55);
    EXPECT_THROW(cl::elasticConcentration(1e8, kTable1), std::domain_error);
}

TEST(RheologicalPressure, HandValue) {
    // 2 b^2 c / (c_c - c)^2 (rho_f nu_f + 2 a rho_s d^2 D) D at c = 0.5, D = 1
    EXPECT_NEAR(cl::rheologicalPressure(0.5, 1.0, kTable1, kCase2), 6.72544983, 1e-7);
    EXPECT_DOUBLE_EQ(cl::rheologicalPressure(0.5, 0.0, kTable1, kCase2), 0.0);
    EXPECT_THROW(cl::rheologicalPressure(0.585, 1.0, kTable1, kCase2), std::domain_error);
}

TEST(RheologicalPressure, InvertsTheSteadyShearLawEq15) {
    // Eq. (16) is Eq. (15) solved for p: feeding p_sr back into I gives c again.
    for (double c : {0.3, 0.5, 0.57}) {
        for (double D : {1e-3, 0.1, 10.0}) {
            const double p = cl::rheologicalPressure(c, D, kTable1, kCase2);
            const double I = cl::combinedNumber(c, p, D, kTable1, kCase2);
            EXPECT_NEAR(cl::steadyShearConcentration(I, kTable1), c, 1e-12) << c << " " << D;
        }
    }
}

TEST(DimensionlessNumbers, Definitions) {
    // I_v = 2 rho_f nu_f D / (c p), I_i = 2 d D / sqrt(c p / rho_s)
    EXPECT_NEAR(cl::viscousNumber(0.5, 100.0, 2.0, kCase2), 2 * 1010 * 1.2e-5 * 2 / 50.0, 1e-15);
    EXPECT_NEAR(cl::inertialNumber(0.5, 100.0, 2.0, kCase2),
                2 * 225e-6 * 2 / std::sqrt(50.0 / 2500.0), 1e-15);
    EXPECT_TRUE(std::isinf(cl::viscousNumber(0.5, 0.0, 2.0, kCase2)));
}

TEST(FrictionCoefficient, LimitsOfEq14) {
    EXPECT_DOUBLE_EQ(cl::frictionCoefficient(0.0, kTable1), 0.43);
    EXPECT_DOUBLE_EQ(cl::frictionCoefficient(0.1, kTable1), 0.5 * (0.43 + 0.82));
    EXPECT_NEAR(cl::frictionCoefficient(1e12, kTable1), 0.82, 1e-10);
    EXPECT_DOUBLE_EQ(cl::frictionCoefficient(INFINITY, kTable1), 0.82);
    cl::ModelParameters noI0 = kTable1;
    noI0.I0 = 0.0;  // Table 3's lower bound: a constant friction eta_2
    EXPECT_DOUBLE_EQ(cl::frictionCoefficient(1e-6, noI0), 0.82);
}

TEST(SolidViscosity, Eq17AndEq12) {
    EXPECT_NEAR(cl::viscoPlasticViscosity(100.0, 900.0, 0.5, 2.0, kCase2),
                1000.0 * 0.5 / (2 * 2500.0 * 2.0), 1e-15);
    EXPECT_THROW(cl::viscoPlasticViscosity(1, 1, 0.5, 0.0, kCase2), std::domain_error);
    EXPECT_DOUBLE_EQ(cl::turbulentSolidViscosity(0.25, 4e-4), 1e-4);
    EXPECT_NEAR(cl::turbulentPressure(0.5, 0.03, kCase2), 2.0 / 3.0 * 2500 * 0.5 * 0.03, 1e-12);
}

TEST(TurbulenceCorrelation, Eq7) {
    // tau_l = 0.165 k / eps = 0.165 s when k = eps
    EXPECT_NEAR(cl::turbulenceCorrelation(0.165, 1.0, 1.0, 10.0), 0.5, 1e-15);
    EXPECT_NEAR(cl::turbulenceCorrelation(0.165, 1.0, 1.0, 0.055), 0.25, 1e-15);
    EXPECT_NEAR(cl::turbulenceCorrelation(1.0, 0.0, 0.0, 1.0), 0.5, 1e-15);
}

TEST(FrictionCoefficient, OverflowFreeFormEqualsEq14) {
    for (double c : {0.3, 0.55, 0.58}) {
        for (double D : {1e-6, 0.1, 10.0}) {
            for (double ps : {1e-3, 10.0, 1e5}) {
                const double I = cl::combinedNumber(c, ps, D, kTable1, kCase2);
                EXPECT_NEAR(cl::frictionCoefficientAt(c, ps, D, kTable1, kCase2),
                            cl::frictionCoefficient(I, kTable1), 1e-12)
                    << c << " " << D << " " << ps;
            }
        }
    }
    // No solid pressure: I -> inf, eta -> eta_2, without an infinity on the way.
    EXPECT_DOUBLE_EQ(cl::frictionCoefficientAt(0.3, 0.0, 1e-6, kTable1, kCase2), 0.82);
    EXPECT_DOUBLE_EQ(cl::frictionCoefficientAt(0.3, 1e-320, 1e-6, kTable1, kCase2), 0.82);
}
