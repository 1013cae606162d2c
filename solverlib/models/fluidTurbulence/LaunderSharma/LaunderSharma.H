/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::fluidTurbulenceModels::LaunderSharma

Description
    The low-Reynolds-number k-epsilon model of Lee & Huang, Eqs. (5)-(6):
    Launder & Sharma (1974) in the epsilon-tilde form (epsilon = 0 at
    walls, the wall dissipation D = 2 nu |grad sqrt(k)|^2 added to the k
    equation, E = 2 nu nu_ft |grad grad u|^2 to the epsilon equation), for
    the fluid phase of volume fraction 1 - c, with the paper's two particle
    terms: the general buoyancy (rho_s - rho_f)(1 - c)(nu_ft / sigma_c)
    grad c . g and the drag correlation 2 rho_s c (1 - alpha) k / tau_p,
    removed from k and, times C_e3 epsilon / k, from epsilon.

    Diffusion is nu + nu_ft / sigma_c for both k and epsilon: the paper
    writes the turbulent part with sigma_c (Eqs. (5)-(6)) and keeps Launder and
    Sharma's molecular part. The -2/3 rho_f k I of T^f is left in the pore
    pressure, as usual.

Usage
    Needs the fields k and epsilon in the start time; in granularProperties:
    \verbatim
    fluidTurbulence
    {
        type    LaunderSharma;
        LaunderSharmaCoeffs
        {
            tau_c       1e30;   // [s], Eq. (7)
            kMin        1e-15;  // [m2/s2], lower bound
            epsilonMin  1e-15;  // [m2/s3]
        }
    }
    \endverbatim
    C_e3 and sigma_c are the Table 1 entries of granularProperties.

SourceFiles
    LaunderSharma.C

\*---------------------------------------------------------------------------*/

#ifndef fluidTurbulenceModels_LaunderSharma_H
#define fluidTurbulenceModels_LaunderSharma_H

#include "fluidTurbulence.H"
#include "closures/Turbulence.hpp"

namespace Foam
{
namespace fluidTurbulenceModels
{

/*---------------------------------------------------------------------------*\
                        Class LaunderSharma Declaration
\*---------------------------------------------------------------------------*/

class LaunderSharma
:
    public fluidTurbulence
{
    // Private data

        const gc::closures::LaunderSharmaConstants constants_;
        const dimensionedScalar kMin_;
        const dimensionedScalar epsilonMin_;

        volScalarField k_;
        volScalarField epsilon_;
        volScalarField nut_;


    // Private Member Functions

        //- Turbulence Reynolds number k^2 / (nu epsilon)
        tmp<volScalarField> Rt() const;

        //- nu_ft = C_mu f_mu k^2 / epsilon from the current k and epsilon
        void correctNut();

public:

    //- Runtime type information
    TypeName("LaunderSharma");


    // Constructors

        LaunderSharma
        (
            const dictionary& dict,
            const volScalarField& c,
            const volVectorField& Uf,
            const surfaceScalarField& phif,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        );


    //- Destructor
    virtual ~LaunderSharma() = default;


    // Member Functions

        virtual tmp<volScalarField> k() const;
        virtual tmp<volScalarField> epsilon() const;
        virtual tmp<volScalarField> nut() const;

        //- Solves Eq. (6), then Eq. (5), then updates nu_ft
        virtual void correct(const volScalarField& tauP);
};


} // End namespace fluidTurbulenceModels
} // End namespace Foam

#endif

// ************************************************************************* //
