/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "fluidTurbulence.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::fluidTurbulence> Foam::fluidTurbulence::New
(
    const dictionary& dict,
    const volScalarField& c,
    const volVectorField& Uf,
    const surfaceScalarField& phif,
    const gc::closures::Material& material,
    const gc::closures::ModelParameters& params
)
{
    const word modelType(dict.lookupOrDefault<word>("type", "laminar"));

    Info<< "Selecting fluidTurbulence " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "fluidTurbulence",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<fluidTurbulence>(cstrIter()(dict, c, Uf, phif, material, params));
}


// ************************************************************************* //
