#include "Engelund.H"
#include "addToRunTimeSelectionTable.H"
#include "closures/ResponseTime.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleResponseTimeModels
{
    defineTypeNameAndDebug(Engelund, 0);
    addToRunTimeSelectionTable(particleResponseTime, Engelund, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleResponseTimeModels::Engelund::Engelund
(
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    particleResponseTime(dict, material)
{
    readCoeff("a_E", params_.aE);
    readCoeff("b_E", params_.bE);
    validateCoeffs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleResponseTimeModels::Engelund::tauPStar
(
    scalar c,
    scalar Re
) const
{
    return gc::closures::tauPStarEngelund(c, Re, params_.aE, params_.bE);  // Eq. (24)
}


// ************************************************************************* //
