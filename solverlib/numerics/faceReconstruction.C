/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "faceReconstruction.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::faceReconstruction::faceReconstruction(const fvMesh& mesh)
:
    SfHat_("SfHat", mesh.Sf()/mesh.magSf()),
    inverse_("reconstructionInverse", inv(fvc::surfaceSum(SfHat_*mesh.Sf())))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField>
Foam::faceReconstruction::operator()(const surfaceScalarField& flux) const
{
    tmp<volVectorField> tfield
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + flux.name() + ')',
                flux.instance(),
                flux.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            inverse_ & fvc::surfaceSum(SfHat_*flux),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    tfield.ref().correctBoundaryConditions();
    return tfield;
}


// ************************************************************************* //
