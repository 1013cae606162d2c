// packingCompression (the solver's optional face-zone compression): the flux
// against a hand value on a row of four cells, its reach, and in a time
// loop that it conserves the grains, keeps c >= 0 and fills the face zone
// up to c_o and never beyond.
#include "OpenFOAMCase.hpp"
#include "packingCompression.H"
#include "fvm.H"
#include "fvc.H"

#include <gtest/gtest.h>

using gc::test::columnMesh;
using gc::test::dictionaryFrom;

namespace {

constexpr double kC0 = 0.55;

// A packed cell (x < 2 cm) and a face zone thinning to the right; the
// grains fall along the face at 3 cm/s
Foam::volScalarField faceZone(Foam::fvMesh& mesh) {
    Foam::volScalarField c(Foam::IOobject("c", mesh.time().timeName(), mesh), mesh,
                           Foam::dimensionedScalar("c", Foam::dimless, 0),
                           Foam::wordList{"zeroGradient", "empty"});
    const double values[] = {0.58, 0.40, 0.20, 0.05};
    forAll(c, celli) c[celli] = values[celli];
    c.correctBoundaryConditions();
    return c;
}

Foam::volVectorField falling(Foam::fvMesh& mesh) {
    return Foam::volVectorField(Foam::IOobject("Us", mesh.time().timeName(), mesh), mesh,
                                Foam::dimensionedVector("Us", Foam::dimVelocity,
                                                        Foam::vector(0, -0.03, 0)),
                                Foam::wordList{"slip", "empty"});
}

gc::closures::Regularisation compressing(double C, int cells) {
    gc::closures::Regularisation r;
    r.packingCompression = C;
    r.packingCompressionCells = cells;
    return r;
}

Foam::surfaceScalarField compressionFlux(double C, int cells) {
    Foam::fvMesh& mesh = columnMesh();
    const Foam::packingCompression compression(compressing(C, cells), kC0, mesh);
    const Foam::volScalarField c(faceZone(mesh));
    mesh.setFluxRequired(c.name());  // for fvMatrix::flux
    return compression.div(c, falling(mesh))().flux();
}

}  // namespace

TEST(PackingCompression, FluxIntoTheFaceZoneIsTheHandValueAndStopsAtItsReach) {
    const Foam::surfaceScalarField near(compressionFlux(1, 1));
    const double magSf = columnMesh().magSf()[0];
    // Face 0 enters the packed cell (c >= c_o): nothing. Face 1 enters the
    // cell next to it: towards -x, C |U_s| |S_f| c_2 (1 - c_1/c_o)
    EXPECT_EQ(near[0], 0);
    EXPECT_NEAR(near[1], -0.03 * magSf * 0.20 * (1 - 0.40 / kC0), 1e-9 * magSf);
    EXPECT_LT(near[1], 0);
    // Face 2 enters a cell two from the packing: beyond a reach of one cell
    EXPECT_EQ(near[2], 0);

    const Foam::surfaceScalarField far(compressionFlux(2, 2));
    EXPECT_NEAR(far[1], 2 * near[1], 1e-9 * magSf);
    EXPECT_NEAR(far[2], -2 * 0.03 * magSf * 0.05 * (1 - 0.20 / kC0), 1e-9 * magSf);
}

TEST(PackingCompression, FillsTheFaceZoneToCoConservingGrainsAndNeverBeyond) {
    Foam::fvMesh& mesh = columnMesh();
    const Foam::packingCompression compression(compressing(1, 4), kC0, mesh);
    Foam::volScalarField c(faceZone(mesh));
    const Foam::volVectorField Us(falling(mesh));
    const double grains = Foam::gSum(c.primitiveField() * mesh.V().field());

    // Implicit Euler with a step of 0.5 s (a compression Courant number of 0.75)
    const Foam::dimensionedScalar rate("rate", Foam::dimless / Foam::dimTime, 2);
    for (int step = 0; step < 400; ++step) {
        const Foam::volScalarField old(c);
        Foam::fvScalarMatrix eqn(Foam::fvm::Sp(rate, c) + compression.div(c, Us) == rate * old);
        eqn.solve(dictionaryFrom("solver smoothSolver; smoother symGaussSeidel; tolerance 1e-15; relTol 0;"));
        forAll(c, celli) ASSERT_GE(c[celli], 0) << "cell " << celli << ", step " << step;
    }

    EXPECT_NEAR(Foam::gSum(c.primitiveField() * mesh.V().field()), grains, 1e-12 * grains);
    EXPECT_NEAR(c[0], 0.58, 1e-12);  // the packing gains nothing
    // The zone's 0.65 of grains gathers against the packing: c_o in the
    // next cell, the rest in the one after, the outermost emptied
    EXPECT_NEAR(c[1], kC0, 1e-6);
    EXPECT_LE(c[1], kC0 + 1e-9);
    EXPECT_NEAR(c[2], 0.65 - kC0, 1e-6);
    EXPECT_LT(c[3], 1e-6);
}
