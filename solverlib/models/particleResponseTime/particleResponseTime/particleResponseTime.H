/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::particleResponseTime

Description
    Particle response time tau_p, the drag parameter of the inter-phase
    momentum transfer c rho_s (u_f - u_s) / tau_p in Eqs. (2) and (4) of
    Lee & Huang. Models are runtime-selectable; each evaluates the
    dimensionless tau_p* of solverlib/closures, scaled by
    rho_s d^2 / (rho_f nu_f).

Usage
    In constant/granularProperties:
    \verbatim
    particleResponseTime
    {
        type    LeeHuangPiecewise;  // RichardsonZaki | Engelund | LeeHuang
        LeeHuangPiecewiseCoeffs
        {
            n       4.65;   // Eq. (20), Re_s < 0.2
            a_E     5000;   // Eq. (24)
            b_E     3.6;
            c_m     0.55;   // Eq. (25): c_m = c_o
        }
    }
    \endverbatim

SourceFiles
    particleResponseTime.C
    particleResponseTimeNew.C

\*---------------------------------------------------------------------------*/

#ifndef particleResponseTime_H
#define particleResponseTime_H

#include "dictionary.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "closures/Parameters.hpp"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class particleResponseTime Declaration
\*---------------------------------------------------------------------------*/

class particleResponseTime
{
protected:

    // Protected data

        //- The <type>Coeffs sub-dictionary (or the model dictionary itself)
        const dictionary& coeffs_;

        //- Grain and fluid properties that scale tau_p*
        const gc::closures::Material material_;

        //- Model coefficients; each model reads the ones it uses
        gc::closures::ResponseTimeParameters params_;


    // Protected Member Functions

        //- Reads key from coeffs_ (default: the current value) and logs it
        void readCoeff(const word& key, scalar& value);

        //- Stops with a FatalIOError on coeffs_ if a coefficient is out of range
        void validateCoeffs() const;


public:

    //- Runtime type information
    TypeName("particleResponseTime");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleResponseTime,
        dictionary,
        (
            const dictionary& dict,
            const gc::closures::Material& material
        ),
        (dict, material)
    );


    // Constructors

        particleResponseTime
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );

        //- No copy construct
        particleResponseTime(const particleResponseTime&) = delete;

        //- No copy assignment
        void operator=(const particleResponseTime&) = delete;


    // Selectors

        //- The model named by the "type" entry of dict
        static autoPtr<particleResponseTime> New
        (
            const dictionary& dict,
            const gc::closures::Material& material
        );


    //- Destructor
    virtual ~particleResponseTime() = default;


    // Member Functions

        //- Dimensionless tau_p* at concentration c and Re_p
        virtual scalar tauPStar(scalar c, scalar Re) const = 0;

        //- tau_p [s] at concentration c and Re_p
        scalar tauP(scalar c, scalar Re) const;

        //- tau_p [s] in every cell and on every boundary face
        tmp<volScalarField> tauP
        (
            const volScalarField& c,
            const volScalarField& Rep
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
