// The friction of the grain film (docs/numerics.md, "Partly filled cells"):
// Eq. (17) on the faces under partly filled cells, with the film's load as
// the contact pressure.

#include "granularRheology.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::granularRheology::filmFaceViscosity
(
    const scalar cFilm,
    const scalar L,
    const scalar gamma
) const
{
    const scalar cf = max(cFilm, SMALL);
    return cf*material_.rhoS*simpleShearViscosity(cf, L/cf, gamma, 0);
}


Foam::scalar Foam::granularRheology::filmFaceFriction
(
    const vector& n,
    const scalar deltaCoeff,
    const filmSide& O,
    const filmSide& N
) const
{
    // The film's load on a face is L of the cell above it, normal to the
    // face: L (n . g_hat)^2; the face is sheared by the tangential jump of
    // the solid velocity over the distance between the cell centres
    const scalar down = n & film_.gravityDirection();   // > 0: O lies above N
    const filmSide& above = down > 0 ? O : N;
    const scalar load = above.L*sqr(down);
    if (load <= 0)
    {
        return 0;
    }
    return filmFaceViscosity(above.c, load, tangentialShearRate(N.Us - O.Us, n, deltaCoeff));
}


void Foam::granularRheology::patchFilmFriction
(
    const volScalarField& c,
    const volVectorField& Us,
    const label patchi,
    scalarField& friction
) const
{
    const fvPatch& patch = c.mesh().boundary()[patchi];
    const fvPatchVectorField& UsPatch = Us.boundaryField()[patchi];
    const volScalarField& L = film_.load();
    const bool wall = !patch.coupled() && UsPatch.fixesValue();
    if (!patch.coupled() && !wall)
    {
        return;
    }

    const scalarField cO(c.boundaryField()[patchi].patchInternalField());
    const scalarField LO(L.boundaryField()[patchi].patchInternalField());
    const vectorField UO(UsPatch.patchInternalField());
    const vectorField nf(patch.nf());
    // A no-slip wall (the bed) under the wall cell: sheared by the wall
    // cell's slip over the wall distance, with nothing beyond it
    scalarField cN(patch.size(), 0);
    scalarField LN(patch.size(), 0);
    vectorField UN(UsPatch);
    if (patch.coupled())
    {
        cN = c.boundaryField()[patchi].patchNeighbourField();
        LN = L.boundaryField()[patchi].patchNeighbourField();
        UN = UsPatch.patchNeighbourField();
    }
    const scalarField& delta =
        wall ? patch.deltaCoeffs() : c.mesh().nonOrthDeltaCoeffs().boundaryField()[patchi];
    forAll(friction, facei)
    {
        friction[facei] = filmFaceFriction
        (
            nf[facei], delta[facei],
            {cO[facei], LO[facei], UO[facei]}, {cN[facei], LN[facei], UN[facei]}
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::granularRheology::filmFriction
(
    const volScalarField& c,
    const volVectorField& Us
) const
{
    const fvMesh& mesh = c.mesh();
    const volScalarField& L = film_.load();
    tmp<surfaceScalarField> tfriction
    (
        new surfaceScalarField
        (
            IOobject("filmFriction", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("filmFriction", dimDynamicViscosity, 0)
        )
    );
    if (!filmFrictionActive_)
    {
        return tfriction;
    }
    surfaceScalarField& friction = tfriction.ref();

    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const surfaceVectorField n(mesh.Sf()/mesh.magSf());
    const surfaceScalarField& deltaCoeffs = mesh.nonOrthDeltaCoeffs();
    forAll(owner, facei)
    {
        const label o = owner[facei];
        const label nb = neighbour[facei];
        friction[facei] = filmFaceFriction
        (
            n[facei], deltaCoeffs[facei], {c[o], L[o], Us[o]}, {c[nb], L[nb], Us[nb]}
        );
    }
    forAll(mesh.boundary(), patchi)
    {
        patchFilmFriction(c, Us, patchi, friction.boundaryFieldRef()[patchi]);
    }
    return tfriction;
}


// ************************************************************************* //
