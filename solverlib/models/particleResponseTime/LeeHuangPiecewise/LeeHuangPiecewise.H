/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::particleResponseTimeModels::LeeHuangPiecewise

Description
    The new model as the continuous piecewise function of Appendix C:
    Eq. (26) below c = 0.5, the larger of Eqs. (26) and (24) above; no root
    search per cell.

    Reference: Lee & Huang, two-phase model for submarine granular flows,
    Eq. (C.1).

Usage
    \verbatim
    particleResponseTime
    {
        type    LeeHuangPiecewise;
        LeeHuangPiecewiseCoeffs
        {
            n       4.65;
            a_E     5000;
            b_E     3.6;
            c_m     0.55;
        }
    }
    \endverbatim

SourceFiles
    LeeHuangPiecewise.C

\*---------------------------------------------------------------------------*/

#ifndef particleResponseTimeModels_LeeHuangPiecewise_H
#define particleResponseTimeModels_LeeHuangPiecewise_H

#include "LeeHuang.H"

namespace Foam
{
namespace particleResponseTimeModels
{

/*---------------------------------------------------------------------------*\
                          Class LeeHuangPiecewise Declaration
\*---------------------------------------------------------------------------*/

class LeeHuangPiecewise
:
    public LeeHuang
{
public:

    //- Runtime type information
    TypeName("LeeHuangPiecewise");


    // Constructors

        LeeHuangPiecewise
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );


    //- Destructor
    virtual ~LeeHuangPiecewise() = default;


    // Member Functions

        virtual scalar tauPStar(scalar c, scalar Re) const;
};


} // End namespace particleResponseTimeModels
} // End namespace Foam

#endif

// ************************************************************************* //
