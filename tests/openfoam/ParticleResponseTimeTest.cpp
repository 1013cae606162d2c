// The particleResponseTime family inside OpenFOAM: runtime selection,
// <type>Coeffs, fields on a blockMesh mesh, and errors for bad input.
#include "OpenFOAMCase.hpp"
#include "closures/ResponseTime.hpp"
#include "particleResponseTime.H"

#include <gtest/gtest.h>

namespace cl = gc::closures;
using gc::test::columnMesh;
using gc::test::dictionaryFrom;

namespace {

const cl::Material kCase2;

Foam::volScalarField uniformField(const char* name, double value, Foam::fvMesh& mesh) {
    return Foam::volScalarField(
        Foam::IOobject(name, mesh.time().timeName(), mesh),
        mesh, Foam::dimensionedScalar("value", Foam::dimless, value));
}

}  // namespace

TEST(ParticleResponseTime, FieldsMatchTheClosuresForEveryModel) {
    Foam::fvMesh& mesh = columnMesh();
    ASSERT_EQ(mesh.nCells(), 4);
    Foam::volScalarField c = uniformField("c", 0.0, mesh);
    const double cells[] = {0.1, 0.3, 0.52, 0.56};
    for (int i = 0; i < 4; ++i) c[i] = cells[i];
    const Foam::volScalarField Rep = uniformField("Rep", 0.1, mesh);

    // Every model of the closures' table, by the OpenFOAM type the case
    // writer names it with
    for (const auto& name : cl::responseTimeModelNames()) {
        const auto model = cl::parseResponseTimeModel(name);
        const std::string typeName = cl::openFoamTypeOf(model);
        const auto dict = dictionaryFrom(("type " + typeName + ";").c_str());
        const auto tauP = Foam::particleResponseTime::New(dict, kCase2)->tauP(c, Rep);
        for (int i = 0; i < 4; ++i) {
            const double expected = cl::responseTime(model, cells[i], 0.1, {}, kCase2);
            EXPECT_NEAR(tauP()[i], expected, 1e-12 * expected) << typeName << " cell " << i;
        }
        // Boundary faces carry the boundary value of c (0 on the walls here).
        const double wall = cl::responseTime(model, 0.0, 0.1, {}, kCase2);
        EXPECT_NEAR(tauP().boundaryField()[0][0], wall, 1e-12 * wall) << typeName;
        EXPECT_TRUE(tauP().dimensions() == Foam::dimTime);
    }
}

TEST(ParticleResponseTime, DimensionalValueAtHandPoint) {
    // RZ tau_p* at c = 0.01, Re_p = 0.1 is 0.0530004456 (by hand); the scale
    // rho_s d^2 / (rho_f nu_f) = 2500 * 225e-6^2 / (1010 * 1.2e-5) s.
    const auto model = Foam::particleResponseTime::New(dictionaryFrom("type RichardsonZaki;"), kCase2);
    EXPECT_NEAR(model->tauP(0.01, 0.1), 0.0530004456 * 2500 * 225e-6 * 225e-6 / (1010 * 1.2e-5),
                1e-12);
}

TEST(ParticleResponseTime, ReadsCoefficientsFromTypeCoeffs) {
    const auto model = Foam::particleResponseTime::New(
        dictionaryFrom("type Engelund; EngelundCoeffs { a_E 2500; b_E 0; }"), kCase2);
    EXPECT_NEAR(model->tauPStar(0.5, 1.0), 1.0 / (2500 * 0.25), 1e-15);
    const auto rz = Foam::particleResponseTime::New(
        dictionaryFrom("type RichardsonZaki; RichardsonZakiCoeffs { n 2.4; }"), kCase2);
    EXPECT_NEAR(rz->tauPStar(0.5, 0.0), std::pow(0.5, 0.4) / 18.0, 1e-15);
}

TEST(ParticleResponseTime, UnknownTypeListsTheValidOnes) {
    try {
        Foam::particleResponseTime::New(dictionaryFrom("type Stokes;"), kCase2);
        FAIL() << "an unknown type was accepted";
    } catch (const Foam::IOerror& e) {
        const std::string message = e.message();
        EXPECT_NE(message.find("Stokes"), std::string::npos) << message;
        EXPECT_NE(message.find("LeeHuangPiecewise"), std::string::npos) << message;
        EXPECT_NE(message.find("RichardsonZaki"), std::string::npos) << message;
    }
}

TEST(ParticleResponseTime, CoefficientOutOfRangeNamesTheKeyword) {
    try {
        Foam::particleResponseTime::New(
            dictionaryFrom("type LeeHuang; LeeHuangCoeffs { c_m 1.5; }"), kCase2);
        FAIL() << "c_m = 1.5 was accepted";
    } catch (const Foam::IOerror& e) {
        const std::string message = e.message();
        EXPECT_NE(message.find("'c_m' = 1.5 is out of range: allowed 0 < c_m < 1"),
                  std::string::npos)
            << message;
    }
}
