/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::particleResponseTimeModels::RichardsonZaki

Description
    Richardson & Zaki (1954) hindered settling: tau_p from the terminal
    velocity of one grain (Eqs. (21)-(22)) with the correction (1 - c)^n (Eq. (19)).

    Reference: Lee & Huang, two-phase model for submarine granular flows,
    Eq. (23).

Usage
    \verbatim
    particleResponseTime
    {
        type    RichardsonZaki;
        RichardsonZakiCoeffs
        {
            n       4.65;   // Eq. (20), Re_s < 0.2
        }
    }
    \endverbatim

SourceFiles
    RichardsonZaki.C

\*---------------------------------------------------------------------------*/

#ifndef particleResponseTimeModels_RichardsonZaki_H
#define particleResponseTimeModels_RichardsonZaki_H

#include "particleResponseTime.H"

namespace Foam
{
namespace particleResponseTimeModels
{

/*---------------------------------------------------------------------------*\
                          Class RichardsonZaki Declaration
\*---------------------------------------------------------------------------*/

class RichardsonZaki
:
    public particleResponseTime
{
public:

    //- Runtime type information
    TypeName("RichardsonZaki");


    // Constructors

        RichardsonZaki
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );


    //- Destructor
    virtual ~RichardsonZaki() = default;


    // Member Functions

        virtual scalar tauPStar(scalar c, scalar Re) const;
};


} // End namespace particleResponseTimeModels
} // End namespace Foam

#endif

// ************************************************************************* //
