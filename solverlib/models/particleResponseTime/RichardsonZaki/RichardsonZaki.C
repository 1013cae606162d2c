#include "RichardsonZaki.H"
#include "addToRunTimeSelectionTable.H"
#include "closures/ResponseTime.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleResponseTimeModels
{
    defineTypeNameAndDebug(RichardsonZaki, 0);
    addToRunTimeSelectionTable(particleResponseTime, RichardsonZaki, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleResponseTimeModels::RichardsonZaki::RichardsonZaki
(
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    particleResponseTime(dict, material)
{
    readCoeff("n", params_.n);
    validateCoeffs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleResponseTimeModels::RichardsonZaki::tauPStar
(
    scalar c,
    scalar Re
) const
{
    return gc::closures::tauPStarRichardsonZaki(c, Re, params_.n);  // Eq. (23)
}


// ************************************************************************* //
