#include "LeeHuang.H"
#include "addToRunTimeSelectionTable.H"
#include "closures/ResponseTime.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleResponseTimeModels
{
    defineTypeNameAndDebug(LeeHuang, 0);
    addToRunTimeSelectionTable(particleResponseTime, LeeHuang, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleResponseTimeModels::LeeHuang::LeeHuang
(
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    particleResponseTime(dict, material)
{
    readCoeff("n", params_.n);
    readCoeff("a_E", params_.aE);
    readCoeff("b_E", params_.bE);
    readCoeff("c_m", params_.cm);
    validateCoeffs();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleResponseTimeModels::LeeHuang::tauPStar
(
    scalar c,
    scalar Re
) const
{
    return gc::closures::tauPStarLeeHuang(c, Re, params_);  // Eq. (27)
}


// ************************************************************************* //
