/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "packingCompression.H"
#include "fvCFD.H"
#include "upwind.H"
#include "gaussConvectionScheme.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::packingCompression::packingCompression
(
    const gc::closures::Regularisation& regularisation,
    const scalar c0,
    const fvMesh& mesh
)
:
    coefficient_(regularisation.packingCompression),
    c0_(c0),
    reach_(regularisation.packingCompressionCells),
    deltaN_("deltaN", dimless/dimLength, 1e-8/cbrt(average(mesh.V()).value()))
{
    Info<< "Packing compression: " << coefficient_ << ", " << reach_ << " cells" << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::packingCompression::nearPacking(const volScalarField& c) const
{
    const fvMesh& mesh = c.mesh();
    tmp<volScalarField> tnear(new volScalarField("nearPacking", pos0(c - c0_)));
    volScalarField& near = tnear.ref();
    const labelUList& own = mesh.owner();
    const labelUList& nbr = mesh.neighbour();

    for (label layer = 0; layer < reach_; ++layer)
    {
        const volScalarField previous(near);
        forAll(own, facei)
        {
            near[own[facei]] = max(near[own[facei]], previous[nbr[facei]]);
            near[nbr[facei]] = max(near[nbr[facei]], previous[own[facei]]);
        }

        // Packed cells on the other side of a processor boundary
        forAll(previous.boundaryField(), patchi)
        {
            const fvPatchScalarField& pp = previous.boundaryField()[patchi];
            if (pp.coupled())
            {
                const scalarField across(pp.patchNeighbourField());
                const labelUList& cells = pp.patch().faceCells();
                forAll(cells, i)
                {
                    near[cells[i]] = max(near[cells[i]], across[i]);
                }
            }
        }
        near.correctBoundaryConditions();
    }
    return tnear;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::fvScalarMatrix> Foam::packingCompression::div
(
    const volScalarField& c,
    const volVectorField& Us
) const
{
    const fvMesh& mesh = c.mesh();

    // Up the gradient of c, at the solid speed
    const surfaceVectorField gradcf(fvc::interpolate(fvc::grad(c)));
    const surfaceScalarField phir
    (
        "phir",
        coefficient_*mag(fvc::interpolate(Us))
       *((gradcf/(mag(gradcf) + deltaN_)) & mesh.Sf())
    );

    // Values in the cell the flux enters
    const surfaceScalarField reversed(-phir);
    const upwind<scalar> downwind(mesh, reversed);
    const surfaceScalarField room(max(1 - downwind.interpolate(c)/c0_, scalar(0)));
    const surfaceScalarField enters(downwind.interpolate(nearPacking(c)));

    surfaceScalarField phic("phic", phir*room*enters);
    forAll(phic.boundaryField(), patchi)
    {
        if (!phic.boundaryField()[patchi].coupled())
        {
            phic.boundaryFieldRef()[patchi] = 0;
        }
    }

    return fv::gaussConvectionScheme<scalar>
    (
        mesh,
        phic,
        tmp<surfaceInterpolationScheme<scalar>>(new upwind<scalar>(mesh, phic))
    ).fvmDiv(phic, c);
}


// ************************************************************************* //
