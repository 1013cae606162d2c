// granularRheology on a mesh: the solid viscosity on the bed's faces is
// Eq. (17) at the wall face (its shear rate, the load extrapolated to it),
// so that the bed's shear stress is the Coulomb stress of that load.
#include "OpenFOAMCase.hpp"
#include "closures/SolidStress.hpp"
#include "granularRheology.H"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;
using gc::test::bedMesh;
using gc::test::dictionaryFrom;

namespace {

// Rows of the 3 x 3 bed, bottom up: packed harder towards the bed
constexpr double kRowC[] = {0.562, 0.558, 0.555};
constexpr double kShear = 2;       // du/dy in the cells [1/s]
constexpr double kExtension = 5;   // du/dx in the cells [1/s], zero on the bed itself
constexpr double kCell = 0.01;     // [m]
constexpr double kDSmall = 1e-6;   // granularRheology's default [1/s]
constexpr double kNuMax = 1;       // [m2/s]
constexpr double kCGap = 1e-3;

struct BedFields {
    Foam::volScalarField c;
    Foam::volVectorField Us;
};

BedFields bedFields(Foam::fvMesh& mesh) {
    BedFields f{
        Foam::volScalarField(Foam::IOobject("c", mesh.time().timeName(), mesh), mesh,
                             Foam::dimensionedScalar("c", Foam::dimless, 0), "zeroGradient"),
        Foam::volVectorField(Foam::IOobject("Us", mesh.time().timeName(), mesh), mesh,
                             Foam::dimensionedVector("Us", Foam::dimVelocity, Foam::Zero),
                             Foam::wordList{"noSlip", "slip", "empty"})};
    forAll(f.c, celli) {
        const Foam::vector& x = mesh.C()[celli];
        f.c[celli] = kRowC[celli / 3];
        f.Us[celli] = Foam::vector(kShear * x.y() + kExtension * x.x(), -kExtension * x.y(), 0);
    }
    f.c.correctBoundaryConditions();
    f.Us.correctBoundaryConditions();
    return f;
}

}  // namespace

TEST(GranularRheology, BedViscosityIsEq17AtTheWallFace) {
    Foam::fvMesh& mesh = bedMesh();
    ASSERT_EQ(mesh.nCells(), 9);
    const Foam::label bottom = mesh.boundaryMesh().findPatchID("bottom");
    ASSERT_EQ(bottom, 0);
    const cl::Material material;
    const cl::ModelParameters params;
    Foam::granularRheology rheology(mesh, dictionaryFrom(""), material);
    BedFields f = bedFields(mesh);
    rheology.correct(f.c, f.Us);

    const Foam::scalarField& nusBed = rheology.nus().boundaryField()[bottom];
    ASSERT_EQ(nusBed.size(), 3);
    for (int face = 0; face < 3; ++face) {
        // The bed cell above the face and the one above it
        const double cP = kRowC[0], cQ = kRowC[1];
        const double x = (face + 0.5) * kCell;
        const double uWallCell = kShear * 0.5 * kCell + kExtension * x;
        // Linear extrapolation of c p_se over half a cell to the bed
        const double loadP = cP * cl::elasticPressure(cP, params);
        const double loadQ = cQ * cl::elasticPressure(cQ, params);
        const double pse = (loadP + 0.5 * (loadP - loadQ)) / cP;
        // Simple shear at the no-slip face: D = gamma/2, gamma = u / (dx/2)
        const double gamma = uWallCell / (0.5 * kCell);
        const double D = std::sqrt(0.25 * gamma * gamma + kDSmall * kDSmall);
        const double psr = cl::rheologicalPressure(cP, D, params, material);
        const double eta = cl::frictionCoefficientAt(cP, pse + psr, D, params, material);
        const double nu = std::min(cl::viscoPlasticViscosity(psr, pse, eta, D, material), kNuMax);
        EXPECT_NEAR(nusBed[face], nu, 1e-12 * nu) << "bed face " << face;

        // So the bed's stress c rho_s nu gamma is the Coulomb stress of the
        // bed's load, eta (c p_s), whatever the wall cell's stretching
        const double stress = cP * material.rhoS * nusBed[face] * gamma;
        EXPECT_NEAR(stress, eta * cP * (pse + psr), 1e-6 * stress) << "bed face " << face;
        EXPECT_LT(nu, kNuMax) << "the test must not sit on the cap";
    }
    ASSERT_LT(kRowC[0], params.cc - kCGap);

    // The slip walls keep the zero-gradient values of their cells
    const Foam::label walls = mesh.boundaryMesh().findPatchID("walls");
    const Foam::labelUList& wallCells = mesh.boundary()[walls].faceCells();
    forAll(wallCells, face) {
        EXPECT_EQ(rheology.nus().boundaryField()[walls][face], rheology.nus()[wallCells[face]]);
    }
}
