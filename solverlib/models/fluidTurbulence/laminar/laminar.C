/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "laminar.H"
#include "addToRunTimeSelectionTable.H"
#include "calculatedFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fluidTurbulenceModels
{
    defineTypeNameAndDebug(laminar, 0);
    addToRunTimeSelectionTable(fluidTurbulence, laminar, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluidTurbulenceModels::laminar::laminar
(
    const dictionary& dict,
    const volScalarField& c,
    const volVectorField& Uf,
    const surfaceScalarField& phif,
    const gc::closures::Material& material,
    const gc::closures::ModelParameters& params
)
:
    fluidTurbulence(dict, c, Uf, phif, material, params)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::laminar::zero
(
    const word& name,
    const dimensionSet& dims
) const
{
    return tmp<volScalarField>
    (
        new volScalarField
        (
            IOobject(name, c_.time().timeName(), c_.mesh()),
            c_.mesh(),
            dimensionedScalar("zero", dims, 0),
            calculatedFvPatchScalarField::typeName
        )
    );
}


Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::laminar::k() const
{
    return zero("k", sqr(dimVelocity));
}


Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::laminar::epsilon() const
{
    return zero("epsilon", sqr(dimVelocity)/dimTime);
}


Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::laminar::nut() const
{
    return zero("nut", dimViscosity);
}


void Foam::fluidTurbulenceModels::laminar::correct(const volScalarField&)
{}


// ************************************************************************* //
