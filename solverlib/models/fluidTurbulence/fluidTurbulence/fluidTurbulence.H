/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::fluidTurbulence

Description
    Turbulence of the fluid phase and what it does to the grains (Sect. 2.1
    of Lee & Huang): the eddy viscosity nu_ft in the fluid stress T^f, the
    turbulent dispersion -(rho_s / tau_p) (1 - c) nu_ft / sigma_c grad c of
    Eqs. (2) and (4), and, through the correlation alpha of Eq. (7), the
    turbulent solid pressure p_st = 2/3 rho_s alpha k (Eq. (11)) and viscosity
    nu_st = alpha nu_ft (Eq. (12)). Models are runtime-selectable: laminar
    (no turbulence) and LaunderSharma (Eqs. (5)-(6)).

    tau_c, the collision time scale of Eq. (7), is not given by the paper;
    the coefficient tau_c (default 1e30 s: collisions never limit) sets it.

Usage
    In constant/granularProperties (absent: laminar):
    \verbatim
    fluidTurbulence
    {
        type    LaunderSharma;      // laminar | LaunderSharma
        LaunderSharmaCoeffs
        {
            tau_c   1e30;           // [s], Eq. (7)
        }
    }
    \endverbatim

SourceFiles
    fluidTurbulence.C
    fluidTurbulenceNew.C

\*---------------------------------------------------------------------------*/

#ifndef fluidTurbulence_H
#define fluidTurbulence_H

#include "dictionary.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"
#include "closures/Parameters.hpp"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class fluidTurbulence Declaration
\*---------------------------------------------------------------------------*/

class fluidTurbulence
{
protected:

    // Protected data

        //- The <type>Coeffs sub-dictionary (or the model dictionary itself)
        const dictionary& coeffs_;

        const volScalarField& c_;
        const volVectorField& Uf_;
        const surfaceScalarField& phif_;
        const gc::closures::Material material_;
        const gc::closures::ModelParameters params_;

        //- Collision time scale of Eq. (7) [s]
        scalar tauC_;

public:

    //- Runtime type information
    TypeName("fluidTurbulence");

    declareRunTimeSelectionTable
    (
        autoPtr,
        fluidTurbulence,
        dictionary,
        (
            const dictionary& dict,
            const volScalarField& c,
            const volVectorField& Uf,
            const surfaceScalarField& phif,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        ),
        (dict, c, Uf, phif, material, params)
    );

    // Constructors

        fluidTurbulence
        (
            const dictionary& dict,
            const volScalarField& c,
            const volVectorField& Uf,
            const surfaceScalarField& phif,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        );

        //- No copy construct
        fluidTurbulence(const fluidTurbulence&) = delete;

        //- No copy assignment
        void operator=(const fluidTurbulence&) = delete;


    // Selectors

        //- The model named by the "type" entry of dict (laminar if none)
        static autoPtr<fluidTurbulence> New
        (
            const dictionary& dict,
            const volScalarField& c,
            const volVectorField& Uf,
            const surfaceScalarField& phif,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        );


    //- Destructor
    virtual ~fluidTurbulence() = default;


    // Member Functions

        //- Turbulent kinetic energy k [m2/s2]
        virtual tmp<volScalarField> k() const = 0;

        //- Dissipation rate epsilon [m2/s3]
        virtual tmp<volScalarField> epsilon() const = 0;

        //- Eddy viscosity nu_ft [m2/s]
        virtual tmp<volScalarField> nut() const = 0;

        //- Solves the model's equations for the current flow
        virtual void correct(const volScalarField& tauP) = 0;

        //- Correlation alpha of grain and fluid motion, Eq. (7)
        tmp<volScalarField> correlation(const volScalarField& tauP) const;

        //- Turbulent solid pressure p_st, Eq. (11) [Pa], at the correlation alpha
        tmp<volScalarField> pst(const volScalarField& alpha) const;

        //- Turbulent solid viscosity nu_st, Eq. (12) [m2/s], at alpha
        tmp<volScalarField> nust(const volScalarField& alpha) const;

        //- Turbulent dispersion on the solid, as F . S_f per face [N]:
        //  -(rho_s / tau_p) (1 - c) nu_ft / sigma_c snGrad(c) |S_f|,
        //  Eq. (4); the fluid gets the opposite, Eq. (2)
        tmp<surfaceScalarField> dispersion(const volScalarField& tauP) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
