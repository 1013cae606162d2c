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
        EXPECT_EQ(cl::settledElasticPressure(c, kTable1.c0, kDefaults, kTable1), cl::elasticPressure(c, kTable1));
        EXPECT_EQ(cl::settledElasticPressureDerivative(c, kTable1.c0, kDefaults, kTable1),
                  cl::elasticPressureDerivative(c, kTable1));
    }
}

TEST(SettledContacts, PressureStartsAtTheSettledConcentration) {
    // Settled at 0.50: no pressure there, and 0.503 carries what 0.553 does
    // under Eq. (13), a few hundred pascals: the weight of a centimetre deposit
    EXPECT_EQ(cl::settledElasticPressure(0.50, 0.50, kDefaults, kTable1), 0.0);
    EXPECT_EQ(cl::settledElasticPressure(0.49, 0.50, kDefaults, kTable1), 0.0);
    EXPECT_NEAR(cl::settledElasticPressure(0.503, 0.50, kDefaults, kTable1), cl::elasticPressure(0.553, kTable1),
                1e-9 * cl::elasticPressure(0.553, kTable1));
    EXPECT_GT(cl::settledElasticPressure(0.503, 0.50, kDefaults, kTable1), 0.0);
    EXPECT_NEAR(cl::settledElasticPressureDerivative(0.51, 0.50, kDefaults, kTable1),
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

TEST(SettledContacts, RestShearFactorScalesTheShearThatBreaksContacts) {
    cl::SettledContactParameters s;
    s.restShearFactor = 30;
    // Sheared at 0.6/s against a rest rate of 0.5/s: broken by default, kept
    // below 30 times that, broken again above it
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 0.6, 0.5, kDefaults, kTable1), kTable1.c0);
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 0.6, 0.5, s, kTable1), 0.52);
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 14.9, 0.5, s, kTable1), 0.52);
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, 15.0, 0.5, s, kTable1), kTable1.c0);
    // Looser than c_settled: no contacts whatever the factor
    EXPECT_EQ(cl::contactOnset(kTable1.c0, 0.45, 0.0, 0.5, s, kTable1), kTable1.c0);
    EXPECT_NO_THROW(cl::validate(s, kTable1));
    s.restShearFactor = 0;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError);
}

TEST(SettledContacts, RestBySpeedCountsASlidingBlockAsMoving) {
    cl::SettledContactParameters s;
    // 1 cm/s over the bed, sheared at D = 0.1 1/s: moving by a grain at
    // 44 1/s, which breaks the contacts that the shear alone keeps
    EXPECT_EQ(cl::restMotionRate(0.1, 0.01, 225e-6, s), 0.1);
    s.restBySpeed = true;
    EXPECT_NEAR(cl::restMotionRate(0.1, 0.01, 225e-6, s), 0.01 / 225e-6, 1e-9);
    EXPECT_EQ(cl::restMotionRate(50.0, 0.01, 225e-6, s), 50.0);
    s.restShearFactor = 30;
    const double motion = cl::restMotionRate(0.1, 0.01, 225e-6, s);
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, motion, 0.5, s, kTable1), kTable1.c0);
    // Creeping at 1 mm/s: 4.4 1/s, below 30 times 0.5 1/s
    EXPECT_EQ(cl::contactOnset(0.52, 0.525, cl::restMotionRate(0.1, 0.001, 225e-6, s), 0.5, s, kTable1), 0.52);
}

TEST(SettledContacts, ValidatesTheLoosestSettledConcentration) {
    EXPECT_NO_THROW(cl::validate(kDefaults, kTable1));
    EXPECT_THROW(cl::validate(cl::SettledContactParameters{0.55}, kTable1), cl::ParameterError);
    EXPECT_THROW(cl::validate(cl::SettledContactParameters{0.0}, kTable1), cl::ParameterError);
}

TEST(SettledContacts, PreparedOnsetCarriesTheLoadAtThePreparedPacking) {
    // Case 3's column at 0.58, 4.2 cm of it above: 356 Pa of submerged weight,
    // carried by an excess of 4.4e-3 over the onset instead of the 0.03 over c_o
    // that gives Eq. (13) 2.6e5 Pa
    const double load = (2500 - 1010) * 9.81 * 0.58 * 0.042;
    const double onset = cl::preparedOnset(0.58, load, kDefaults, kTable1);
    EXPECT_NEAR(cl::settledElasticPressure(0.58, onset, kDefaults, kTable1), load, 1e-9 * load);
    EXPECT_NEAR(0.58 - onset, 4.4e-3, 1e-4);
    EXPECT_GT(cl::elasticPressure(0.58, kTable1), 2.5e5);
    // No load: the onset is the packing itself
    EXPECT_NEAR(cl::preparedOnset(0.58, 0.0, kDefaults, kTable1), 0.58, 1e-12);
}

TEST(SettledContacts, StiffOnsetCarriesTheLoadWithTheStiffnessOfEquation13AtC) {
    // The same column: Eq. (13)'s increment from the onset carries the 356 Pa
    // with Eq. (13)'s slope at 0.58, 3e7 Pa, by an excess of about 1.2e-5
    // instead of the 4.4e-3 of the shifted law, whose slope there is 2.8e5
    cl::SettledContactParameters stiff;
    stiff.stiffOnset = true;
    const double load = (2500 - 1010) * 9.81 * 0.58 * 0.042;
    const double onset = cl::preparedOnset(0.58, load, stiff, kTable1);
    EXPECT_NEAR(cl::settledElasticPressure(0.58, onset, stiff, kTable1), load, 1e-6 * load);
    EXPECT_NEAR(0.58 - onset, load / cl::elasticPressureDerivative(0.58, kTable1), 1e-7);
    EXPECT_NEAR(0.58 - onset, 1.2e-5, 1e-6);
    EXPECT_EQ(cl::settledElasticPressureDerivative(0.58, onset, stiff, kTable1),
              cl::elasticPressureDerivative(0.58, kTable1));
    const double shifted = cl::preparedOnset(0.58, load, kDefaults, kTable1);
    EXPECT_GT(cl::elasticPressureDerivative(0.58, kTable1),
              50 * cl::settledElasticPressureDerivative(0.58, shifted, kDefaults, kTable1));
    // No contact below the onset; at c_o and below it, the laws of settled contacts
    EXPECT_EQ(cl::settledElasticPressure(onset - 1e-6, onset, stiff, kTable1), 0.0);
    EXPECT_EQ(cl::settledElasticPressureDerivative(onset - 1e-6, onset, stiff, kTable1), 0.0);
    for (double c : {0.3, 0.55, 0.58}) {
        EXPECT_EQ(cl::settledElasticPressure(c, kTable1.c0, stiff, kTable1), cl::elasticPressure(c, kTable1));
    }
    EXPECT_EQ(cl::settledElasticPressure(0.503, 0.50, stiff, kTable1),
              cl::settledElasticPressure(0.503, 0.50, kDefaults, kTable1));
}

TEST(SettledContacts, OnlyAPackingDenserThanItsBedNeedsDilates) {
    // Case 3's column, 356 Pa at its bed: Eq. (13) gives 0.58 2.6e5 Pa
    EXPECT_TRUE(cl::dilatantPacking(0.58, (2500 - 1010) * 9.81 * 0.58 * 0.042, kTable1));
    // Case 2's, 380 Pa at its bed, where Eq. (13) gives 0.553 90 Pa
    const double looseLoad = (2500 - 1010) * 9.81 * 0.553 * 0.048;
    EXPECT_FALSE(cl::dilatantPacking(0.553, looseLoad, kTable1));
    EXPECT_TRUE(cl::dilatantPacking(0.553, 0.2 * looseLoad, kTable1));
    // At the equilibrium of Eq. (13) itself, nothing to dilate
    EXPECT_FALSE(cl::dilatantPacking(0.56, cl::elasticPressure(0.56, kTable1), kTable1));
}

TEST(SettledContacts, ShearedOnsetRelaxesToCoOverTheDilationStrain) {
    cl::SettledContactParameters s;
    s.dilationStrain = 0.3;
    const double c0 = kTable1.c0;
    // Unsheared: kept; sheared by the dilation strain: 1/e of the excess left
    EXPECT_EQ(cl::shearedOnset(0.576, 0.58, 0.0, s, kTable1), 0.576);
    EXPECT_NEAR(cl::shearedOnset(0.576, 0.58, 0.3, s, kTable1), c0 + 0.026 / std::exp(1.0), 1e-12);
    // Two half strains are one whole
    const double half = cl::shearedOnset(0.576, 0.58, 0.15, s, kTable1);
    EXPECT_NEAR(cl::shearedOnset(half, 0.58, 0.15, s, kTable1), cl::shearedOnset(0.576, 0.58, 0.3, s, kTable1),
                1e-12);
    // A packing that dilates below its onset takes it down with it, never below c_o
    EXPECT_EQ(cl::shearedOnset(0.576, 0.57, 0.0, s, kTable1), 0.57);
    EXPECT_EQ(cl::shearedOnset(0.576, 0.52, 0.0, s, kTable1), c0);
}

TEST(SettledContacts, ValidatesTheDilationStrain) {
    cl::SettledContactParameters s;
    s.dilationStrain = 0.3;
    EXPECT_NO_THROW(cl::validate(s, kTable1));
    s.dilationStrain = -0.1;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError);
}

TEST(SettledContacts, APreparedPackingLosesItsGeostaticRatioOverTheDilationStrain) {
    cl::SettledContactParameters s;
    s.dilationStrain = 3;
    s.restLateralRatio = 0.6;
    // Unsheared it keeps K_0; sheared by the dilation strain, 1 - 0.4/e
    EXPECT_EQ(cl::shearedLateralRatio(0.6, 0.0, s), 0.6);
    EXPECT_NEAR(cl::shearedLateralRatio(0.6, 3.0, s), 1.0 - 0.4 * std::exp(-1.0), 1e-15);
    // Two half strains are one whole one: a history, not a function of the step
    EXPECT_NEAR(cl::shearedLateralRatio(cl::shearedLateralRatio(0.6, 1.5, s), 1.5, s),
                cl::shearedLateralRatio(0.6, 3.0, s), 1e-15);
    EXPECT_NEAR(cl::shearedLateralRatio(0.6, 300.0, s), 1.0, 1e-15);
    // Isotropic stays isotropic, to the last bit
    EXPECT_EQ(cl::shearedLateralRatio(1.0, 0.7, s), 1.0);
    EXPECT_NO_THROW(cl::validate(s, kTable1));
    for (double bad : {0.0, -0.5, 1.2}) {
        s.restLateralRatio = bad;
        EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError) << bad;
    }
    s.restLateralRatio = 0.6;
    s.dilationStrain = 0;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError) << "no prepared packing";
}

TEST(SettledContacts, APreparedPackingHasAPeakFrictionUntilItHasDilated) {
    cl::SettledContactParameters s;
    const double c0 = kTable1.c0;
    // Off by default: Eq. (14) as written, to the last bit
    EXPECT_EQ(cl::peakFriction(0.579, 1.0, s, kTable1), 0.0);
    s.dilationStrain = 3;
    s.peakFriction = 4;
    // Case 3's prepared onset, 0.579: 4 x 0.029 on top of eta(I)
    EXPECT_NEAR(cl::peakFriction(0.579, 1.0, s, kTable1), 4 * (0.579 - c0), 1e-15);
    // Dilated to c_o, or a settled packing below it: none
    EXPECT_EQ(cl::peakFriction(c0, 1.0, s, kTable1), 0.0);
    EXPECT_EQ(cl::peakFriction(0.52, 1.0, s, kTable1), 0.0);
    // It falls with the onset as the packing is sheared (shearedOnset)
    const double sheared = cl::shearedOnset(0.579, 0.579, 3.0, s, kTable1);
    EXPECT_NEAR(cl::peakFriction(sheared, 1.0, s, kTable1), 4 * (0.579 - c0) * std::exp(-1.0), 1e-12);
    EXPECT_NO_THROW(cl::validate(s, kTable1));
    s.peakFriction = -1;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError);
    s.peakFriction = 4;
    s.dilationStrain = 0;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError) << "no prepared packing";
}

TEST(SettledContacts, APeakStrainLosesThePeakOverAStrainOfItsOwn) {
    cl::SettledContactParameters s;
    s.dilationStrain = 3;
    s.peakFriction = 8;
    // Off: the share is kept whatever the strain, the peak follows the onset
    EXPECT_EQ(cl::shearedPeakShare(1.0, 0.5, s), 1.0);
    s.peakStrain = 0.05;
    // One peak strain keeps 1/e of the peak; two steps of half of it, the same
    EXPECT_NEAR(cl::shearedPeakShare(1.0, 0.05, s), std::exp(-1.0), 1e-15);
    EXPECT_NEAR(cl::shearedPeakShare(cl::shearedPeakShare(1.0, 0.025, s), 0.025, s), std::exp(-1.0),
                1e-15);
    EXPECT_EQ(cl::shearedPeakShare(0.4, 0.0, s), 0.4) << "unsheared, kept";
    // The friction is the onset's peak times that share
    const double c0 = kTable1.c0;
    EXPECT_NEAR(cl::peakFriction(0.579, std::exp(-1.0), s, kTable1), 8 * (0.579 - c0) * std::exp(-1.0),
                1e-15);
    EXPECT_NO_THROW(cl::validate(s, kTable1));
    s.peakStrain = -0.01;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError);
    s.peakStrain = 0.05;
    s.peakFriction = 0;
    EXPECT_THROW(cl::validate(s, kTable1), cl::ParameterError) << "no peak to lose";
}

TEST(SettledContacts, FacesAcrossGravityCarryTheWholeGradientAndFacesAlongItTheRatioOfTheirLoad) {
    // A face of vertical normal ((n . g_hat)^2 = 1) carries the weight: all of it
    EXPECT_EQ(cl::faceLateralShare(1.0, 0.6, 300.0, 0.6, 290.0), 1.0);
    // A face of horizontal normal inside a prepared packing: K_0
    EXPECT_DOUBLE_EQ(cl::faceLateralShare(0.0, 0.6, 300.0, 0.6, 290.0), 0.6);
    // A free face takes the packing's ratio, whichever side it is on
    EXPECT_DOUBLE_EQ(cl::faceLateralShare(0.0, 0.6, 300.0, 1.0, 0.0), 0.6);
    EXPECT_DOUBLE_EQ(cl::faceLateralShare(0.0, 1.0, 0.0, 0.6, 300.0), 0.6);
    // Between a prepared and a sheared packing under the same load: halfway
    EXPECT_DOUBLE_EQ(cl::faceLateralShare(0.0, 0.6, 200.0, 1.0, 200.0), 0.8);
    // At 45 deg: n.(K_0 I + (1 - K_0) g g).n = K_0 + (1 - K_0) / 2
    EXPECT_DOUBLE_EQ(cl::faceLateralShare(0.5, 0.6, 300.0, 0.6, 300.0), 0.8);
    // Isotropic cells, or no contacts at all: exactly 1, the paper's model bit for bit
    for (double alignment : {0.0, 0.3, 1.0}) {
        EXPECT_EQ(cl::faceLateralShare(alignment, 1.0, 300.0, 1.0, 10.0), 1.0);
        EXPECT_EQ(cl::faceLateralShare(alignment, 1.0, 0.0, 1.0, 0.0), 1.0);
    }
}
