// fluxMemory (the old face flux in the momentum's time derivative): the
// relative share is v1912's fvc::ddtCorr; the Courant share is 1 minus the
// Courant number of the difference between the old face flux and the
// interpolated old cell velocity, so that it tends to 1 as the step shrinks.
#include "OpenFOAMCase.hpp"
#include "fluxMemory.H"
#include "fvcDdt.H"
#include "fvcFlux.H"

#include <gtest/gtest.h>

#include <cmath>

using gc::test::bedMesh;
using gc::test::dictionaryFrom;

namespace {

// A shear flow, and face fluxes that differ from its interpolation by a
// share of it that varies from face to face (as at a surface or a front)
struct OldFields {
    Foam::volVectorField U;
    Foam::surfaceScalarField phi;
};

OldFields oldFields(Foam::fvMesh& mesh) {
    OldFields f{Foam::volVectorField(Foam::IOobject("U", mesh.time().timeName(), mesh), mesh,
                                     Foam::dimensionedVector("U", Foam::dimVelocity, Foam::Zero),
                                     Foam::wordList{"noSlip", "slip", "empty"}),
                Foam::surfaceScalarField(Foam::IOobject("phi", mesh.time().timeName(), mesh), mesh,
                                         Foam::dimensionedScalar("phi", Foam::dimVolume / Foam::dimTime, 0))};
    forAll(f.U, celli) {
        const Foam::vector& x = mesh.C()[celli];
        f.U[celli] = Foam::vector(0.1 + 3 * x.y(), 0.05 - 2 * x.x(), 0);
    }
    f.U.correctBoundaryConditions();
    f.phi = Foam::fvc::flux(f.U);
    forAll(f.phi, facei) { f.phi[facei] *= 1 + 0.3 * (facei % 4) - 0.5 * (facei % 3); }
    f.U.oldTime();
    f.phi.oldTime();
    return f;
}

}  // namespace

TEST(FluxMemory, RelativeShareIsOpenFOAMsDdtCorr) {
    Foam::fvMesh& mesh = bedMesh();
    const OldFields f = oldFields(mesh);
    const Foam::fluxMemory memory(mesh, dictionaryFrom(""));
    ASSERT_EQ(memory.type(), Foam::fluxMemory::coupling::relative);
    const Foam::surfaceScalarField ours(memory.ddtCorr(f.U, f.phi));
    const Foam::surfaceScalarField openFoams(Foam::fvc::ddtCorr(f.U, f.phi));
    forAll(ours, facei) { EXPECT_EQ(ours[facei], openFoams[facei]) << "face " << facei; }
}

TEST(FluxMemory, CourantShareKeepsTheOldFluxAsTheStepShrinks) {
    Foam::fvMesh& mesh = bedMesh();
    Foam::Time& runTime = const_cast<Foam::Time&>(mesh.time());
    const Foam::scalar deltaT0 = runTime.deltaTValue();
    const OldFields f = oldFields(mesh);
    const Foam::fluxMemory memory(mesh, dictionaryFrom("fluxMemory courant;"));
    const Foam::surfaceScalarField phiCorr(f.phi.oldTime() - Foam::fvc::flux(f.U.oldTime()));

    int reduced = 0;
    for (const Foam::scalar dt : {1.0, 1e-2, 1e-4}) {
        runTime.setDeltaT(dt, false);
        const Foam::surfaceScalarField share(memory.courantShare(phiCorr));
        const Foam::surfaceScalarField corr(memory.ddtCorr(f.U, f.phi));
        forAll(share, facei) {
            const double courant =
                std::abs(phiCorr[facei]) * dt * mesh.deltaCoeffs()[facei] / mesh.magSf()[facei];
            const double expected = 1 - std::min(courant, 1.0);
            EXPECT_NEAR(share[facei], expected, 1e-12) << "dt " << dt << ", face " << facei;
            EXPECT_NEAR(corr[facei], expected * phiCorr[facei] / dt, 1e-9 * std::abs(phiCorr[facei]) / dt)
                << "dt " << dt << ", face " << facei;
            // What a step forgets, (1 - share) phiCorr, is proportional to the step
            EXPECT_LE(1 - share[facei], courant + 1e-15);
            if (dt == 1.0 && share[facei] < 0.5) ++reduced;
            if (dt == 1e-4) EXPECT_GT(share[facei], 0.99) << "face " << facei;
        }
    }
    EXPECT_GT(reduced, 0) << "the test's flux differences must matter at the long step";
    runTime.setDeltaT(deltaT0, false);
}

TEST(FluxMemory, UnknownShareIsRefusedWithTheAllowedOnes) {
    Foam::fvMesh& mesh = bedMesh();
    try {
        const Foam::fluxMemory memory(mesh, dictionaryFrom("fluxMemory full;"));
        FAIL() << "fluxMemory full was accepted";
    } catch (const Foam::error& e) {
        EXPECT_NE(std::string(e.message()).find("allowed relative or courant"), std::string::npos)
            << e.message();
    }
}
