// solveComponents (the solver's mixture predictor): the components it solves
// are those fvMatrix::solve gives, boundary conditions included (the bed's
// side walls slip: their implicit coefficients differ between components),
// and the others keep their values.
#include "OpenFOAMCase.hpp"
#include "componentSolve.H"
#include "fvm.H"

#include <gtest/gtest.h>

using gc::test::bedMesh;

namespace {

Foam::volVectorField velocity(Foam::fvMesh& mesh, const Foam::vector& value) {
    return Foam::volVectorField(Foam::IOobject("U", mesh.time().timeName(), mesh), mesh,
                                Foam::dimensionedVector("U", Foam::dimVelocity, value),
                                Foam::wordList{"noSlip", "slip", "empty"});
}

// A diffusion problem with a different source in each component
Foam::tmp<Foam::fvVectorMatrix> diffusion(Foam::volVectorField& U) {
    const Foam::fvMesh& mesh = U.mesh();
    Foam::volVectorField source(Foam::IOobject("source", mesh.time().timeName(), mesh), mesh,
                                Foam::dimensionedVector("source", Foam::dimVelocity / Foam::dimTime,
                                                        Foam::Zero));
    forAll(source, celli) {
        const Foam::vector& x = mesh.C()[celli];
        source[celli] = Foam::vector(1 + 30 * x.y(), 2 - 50 * x.x(), 0);
    }
    const Foam::dimensionedScalar rate("rate", Foam::dimless / Foam::dimTime, 10);
    const Foam::dimensionedScalar nu("nu", Foam::dimViscosity, 1e-3);
    return Foam::fvm::Sp(rate, U) - Foam::fvm::laplacian(nu, U) == source;
}

}  // namespace

TEST(ComponentSolve, SolvedComponentsMatchFvMatrixSolveAndTheOthersKeepTheirValues) {
    Foam::fvMesh& mesh = bedMesh();
    const Foam::vector start(0.3, -0.7, 0);

    Foam::volVectorField whole(velocity(mesh, start));
    diffusion(whole).ref().solve();

    for (const Foam::label cmpt : {0, 1}) {
        Foam::volVectorField part(velocity(mesh, start));
        Foam::fvVectorMatrix eqn(diffusion(part));
        Foam::solveComponents(eqn, Foam::labelList({cmpt}));
        const Foam::label other = 1 - cmpt;
        forAll(part, celli) {
            EXPECT_NEAR(part[celli][cmpt], whole[celli][cmpt], 1e-12) << "cell " << celli;
            EXPECT_EQ(part[celli][other], start[other]) << "cell " << celli;
        }
        // The solution is not the start: the check above can fail
        EXPECT_GT(Foam::mag(whole[4][cmpt] - start[cmpt]), 0.01);
    }
}

TEST(ComponentSolve, GravityAxisIsTheCoordinateAxisGravityLiesAlong) {
    EXPECT_EQ(Foam::gravityAxis(Foam::vector(0, -1, 0)), 1);
    EXPECT_EQ(Foam::gravityAxis(Foam::vector(0, 0, 1)), 2);
    const Foam::vector tilted(Foam::vector(0.5, -1, 0) / Foam::mag(Foam::vector(0.5, -1, 0)));
    EXPECT_EQ(Foam::gravityAxis(tilted), -1);
}
