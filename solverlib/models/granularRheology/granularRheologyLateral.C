// The geostatic stress of a prepared packing (docs/physics.md): on each
// face, the share of grad(c p_se) of Eq. (4) it carries.

#include "granularRheology.H"
#include "closures/SettledContacts.hpp"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRheology::scaleByElasticFaceShare
(
    const volScalarField& c,
    surfaceScalarField& field
) const
{
    // Isotropic contacts: every face carries all of it, nothing to do
    if (!contacts_.anisotropic())
    {
        return;
    }

    const fvMesh& mesh = pse_.mesh();
    const volScalarField& ratio = contacts_.lateralRatio();
    const volScalarField cPse(c*pse_);
    const surfaceVectorField& Sf = mesh.Sf();
    const surfaceScalarField& magSf = mesh.magSf();
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    forAll(owner, facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];
        field[facei] *= gc::closures::faceLateralShare
        (
            sqr((Sf[facei] & gHat_)/magSf[facei]), ratio[o], cPse[o], ratio[n], cPse[n]
        );
    }

    // Processor faces take the neighbour rank's cell; on the other
    // boundaries the wall cell's ratio (grad(c p_se) vanishes across them)
    forAll(mesh.boundary(), patchi)
    {
        const fvPatchScalarField& patchRatio = ratio.boundaryField()[patchi];
        const fvPatchScalarField& patchCPse = cPse.boundaryField()[patchi];
        const scalarField kO(patchRatio.patchInternalField());
        const scalarField pO(patchCPse.patchInternalField());
        scalarField kN(kO);
        scalarField pN(pO);
        if (patchRatio.coupled())
        {
            kN = patchRatio.patchNeighbourField();
            pN = patchCPse.patchNeighbourField();
        }
        const vectorField& patchSf = Sf.boundaryField()[patchi];
        const scalarField& patchMagSf = magSf.boundaryField()[patchi];
        scalarField& patchField = field.boundaryFieldRef()[patchi];
        forAll(patchField, facei)
        {
            patchField[facei] *= gc::closures::faceLateralShare
            (
                sqr((patchSf[facei] & gHat_)/patchMagSf[facei]),
                kO[facei], pO[facei], kN[facei], pN[facei]
            );
        }
    }
}


// ************************************************************************* //
