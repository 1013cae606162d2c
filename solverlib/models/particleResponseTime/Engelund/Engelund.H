/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::particleResponseTimeModels::Engelund

Description
    Engelund (1953) pressure drop through a packed bed (Forchheimer form,
    Appendix B): tau_p ~ 1 / (a_E c^2 + b_E Re_p).

    Reference: Lee & Huang, two-phase model for submarine granular flows,
    Eq. (24).

Usage
    \verbatim
    particleResponseTime
    {
        type    Engelund;
        EngelundCoeffs
        {
            a_E     5000;
            b_E     3.6;
        }
    }
    \endverbatim

SourceFiles
    Engelund.C

\*---------------------------------------------------------------------------*/

#ifndef particleResponseTimeModels_Engelund_H
#define particleResponseTimeModels_Engelund_H

#include "particleResponseTime.H"

namespace Foam
{
namespace particleResponseTimeModels
{

/*---------------------------------------------------------------------------*\
                          Class Engelund Declaration
\*---------------------------------------------------------------------------*/

class Engelund
:
    public particleResponseTime
{
public:

    //- Runtime type information
    TypeName("Engelund");


    // Constructors

        Engelund
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );


    //- Destructor
    virtual ~Engelund() = default;


    // Member Functions

        virtual scalar tauPStar(scalar c, scalar Re) const;
};


} // End namespace particleResponseTimeModels
} // End namespace Foam

#endif

// ************************************************************************* //
