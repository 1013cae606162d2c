#include "particleResponseTime.H"

// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::particleResponseTime> Foam::particleResponseTime::New
(
    const dictionary& dict,
    const gc::closures::Material& material
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "Selecting particleResponseTime " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "particleResponseTime",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<particleResponseTime>(cstrIter()(dict, material));
}


// ************************************************************************* //
