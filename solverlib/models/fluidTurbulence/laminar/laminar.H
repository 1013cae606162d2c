/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::fluidTurbulenceModels::laminar

Description
    No fluid turbulence: k = epsilon = nu_ft = 0, so that p_st, nu_st and
    the turbulent dispersion vanish and T^f is the viscous stress alone.

Usage
    \verbatim
    fluidTurbulence { type laminar; }
    \endverbatim

SourceFiles
    laminar.C

\*---------------------------------------------------------------------------*/

#ifndef fluidTurbulenceModels_laminar_H
#define fluidTurbulenceModels_laminar_H

#include "fluidTurbulence.H"

namespace Foam
{
namespace fluidTurbulenceModels
{

/*---------------------------------------------------------------------------*\
                           Class laminar Declaration
\*---------------------------------------------------------------------------*/

class laminar
:
    public fluidTurbulence
{
    // Private Member Functions

        tmp<volScalarField> zero(const word& name, const dimensionSet& dims) const;

public:

    //- Runtime type information
    TypeName("laminar");


    // Constructors

        laminar
        (
            const dictionary& dict,
            const volScalarField& c,
            const volVectorField& Uf,
            const surfaceScalarField& phif,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        );


    //- Destructor
    virtual ~laminar() = default;


    // Member Functions

        virtual tmp<volScalarField> k() const;
        virtual tmp<volScalarField> epsilon() const;
        virtual tmp<volScalarField> nut() const;
        virtual void correct(const volScalarField& tauP);
};


} // End namespace fluidTurbulenceModels
} // End namespace Foam

#endif

// ************************************************************************* //
