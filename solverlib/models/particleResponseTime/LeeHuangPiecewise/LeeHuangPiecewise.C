#include "LeeHuangPiecewise.H"
#include "addToRunTimeSelectionTable.H"
#include "closures/ResponseTime.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace particleResponseTimeModels
{
    defineTypeNameAndDebug(LeeHuangPiecewise, 0);
    addToRunTimeSelectionTable(particleResponseTime, LeeHuangPiecewise, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleResponseTimeModels::LeeHuangPiecewise::LeeHuangPiecewise
(
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    LeeHuang(dict, material)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleResponseTimeModels::LeeHuangPiecewise::tauPStar
(
    scalar c,
    scalar Re
) const
{
    return gc::closures::tauPStarPiecewise(c, Re, params_);  // Eq. (C.1)
}


// ************************************************************************* //
