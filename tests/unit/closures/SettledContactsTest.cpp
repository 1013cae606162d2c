// Settled contacts (docs/physics.md): the shifted contact law of Eq. (13),
// the rest criterion from Eq. (19) and the onset's update rule.
#include "closures/SettledContacts.hpp"
#include "closures/Parameters.hpp"
#include "closures/Settling.hpp"
#include "closures/SolidStress.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;

namespace {
const cl::ModelParameters kTable1;
const cl::SettledContactParameters kDefaults;
}  // namespace

TEST(SettledContacts, OnsetAtCoIsEquation13ToTheLastBit) {
    for (double c : {0.3, 0.55, 0.5512, 0.58, 0.63}) {
        EXPECT_EQ(cl::settledElasticPressure(c, kTable1.c0, kTable1), cl::elasticPressure(c, kTable1));
        EXPECT_EQ(cl::settledElasticPressureDerivative(c, kTable1.c0, kTable1),
                  cl::elasticPressureDerivative(c, kTable1));
    }
}

TEST(SettledContacts, PressureStartsAtTheSettledConcentration) {
    // Settled at 0.50: no pressure there, and 0.503 carries what 0.553 does
    // under Eq. (13), a few hundred pascals: the weight of a centimetre deposit
    EXPECT_EQ(cl::settledElasticPressure(0.50, 0.50, kTable1), 0.0);
    EXPECT_EQ(cl::settledElasticPressure(0.49, 0.50, kTable1), 0.0);
    EXPECT_NEAR(cl::settledElasticPressure(0.503, 0.50, kTable1), cl::elasticPressure(0.553, kTable1),
                1e-9 * cl::elasticPressure(0.553, kTable1));
    EXPECT_GT(cl::settledElasticPressure(0.503, 0.50, kTable1), 0.0);
    EXPECT_NEAR(cl::settledElasticPressureDerivative(0.51, 0.50, kTable1),
                cl::elasticPressureDerivative(0.56, kTable1), 1e-6);
}

TEST(SettledContacts, RestShearRateIsHinderedSettlingOverOneGrain) {
    const cl::Material m;  // Cases 2 and 3
    const double ws = cl::terminalVelocity(m);
    const double n = cl::richardsonZakiExponent(cl::settlingReynolds(m));
    // w_s = 3.3 mm/s (Stokes 3.4), n = 4.65: at c = 0.5, 0.13 mm/s over 225 um
    EXPECT_NEAR(cl::restShearRate(ws, n, 0.5, m.d), ws * std::pow(0.5, 4.65) / 225e-6, 1e-12);
    EXPECT_GT(cl::restShearRate(ws, n, 0.5, m.d), 0.4);
    EXPECT_LT(cl::restShearRate(ws, n, 0.5, m.d), 0.8);
    EXPECT_GT(cl::restShearRate(ws, n, 0.45, m.d), cl::restShearRate(ws, n, 0.5, m.d));
}

TEST(SettledContacts, OnsetLocksAtRestAndBreaksUnderShear) {
    const double c0 = kTable1.c0;
    // At rest in [c_settled, c_o): the onset drops to c and stays as the cell compacts
    EXPECT_EQ(cl::contactOnset(c0, 0.52, 0.1, 0.5, kDefaults, kTable1), 0.52);
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 0.1, 0.5, kDefaults, kTable1), 0.52);
    EXPECT_EQ(cl::contactOnset(0.52, 0.51, 0.1, 0.5, kDefaults, kTable1), 0.51);
    // Sheared faster than it settles: contacts broken, Eq. (13) as written
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 0.6, 0.5, kDefaults, kTable1), c0);
    // Looser than c_settled, or a packing above c_o that never settled below it
    EXPECT_EQ(cl::contactOnset(c0, 0.45, 0.0, 0.5, kDefaults, kTable1), c0);
    EXPECT_EQ(cl::contactOnset(c0, 0.58, 0.0, 0.5, kDefaults, kTable1), c0);
}

TEST(SettledContacts, ValidatesTheLoosestSettledConcentration) {
    EXPECT_NO_THROW(cl::validate(kDefaults, kTable1));
    EXPECT_THROW(cl::validate(cl::SettledContactParameters{0.55}, kTable1), cl::ParameterError);
    EXPECT_THROW(cl::validate(cl::SettledContactParameters{0.0}, kTable1), cl::ParameterError);
}
