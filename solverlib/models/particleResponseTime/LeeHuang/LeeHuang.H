/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::particleResponseTimeModels::LeeHuang

Description
    The new model: Camenen's hindered settling (Eq. (26)) up to the upper
    root c_r of Eq. (28), the Engelund limiter (Eq. (24)) above it.

    Reference: Lee & Huang, two-phase model for submarine granular flows,
    Eqs. (26)-(28).

Usage
    \verbatim
    particleResponseTime
    {
        type    LeeHuang;
        LeeHuangCoeffs
        {
            n       4.65;
            a_E     5000;
            b_E     3.6;
            c_m     0.55;
        }
    }
    \endverbatim

SourceFiles
    LeeHuang.C

\*---------------------------------------------------------------------------*/

#ifndef particleResponseTimeModels_LeeHuang_H
#define particleResponseTimeModels_LeeHuang_H

#include "particleResponseTime.H"

namespace Foam
{
namespace particleResponseTimeModels
{

/*---------------------------------------------------------------------------*\
                          Class LeeHuang Declaration
\*---------------------------------------------------------------------------*/

class LeeHuang
:
    public particleResponseTime
{
public:

    //- Runtime type information
    TypeName("LeeHuang");


    // Constructors

        LeeHuang
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );


    //- Destructor
    virtual ~LeeHuang() = default;


    // Member Functions

        virtual scalar tauPStar(scalar c, scalar Re) const;
};


} // End namespace particleResponseTimeModels
} // End namespace Foam

#endif

// ************************************************************************* //
