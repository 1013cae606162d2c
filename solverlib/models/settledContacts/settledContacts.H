/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::settledContacts

Description
    The concentration c* at which each cell's grains came to rest, the onset
    of their contact law (docs/physics.md, "Settled contacts"; an option, not
    part of the paper's model). Eq. (13) gives grains no contact pressure
    below c_o; with the option on, grains at rest (D < F w(c)/d, w the
    hindered settling of Eq. (19), F = rest_shear_factor) at c_settled <= c
    < c_o keep the c they settled at as c*, and granularRheology evaluates
    Eq. (13) from there, p_se(c + c_o - c*). A faster shear breaks the
    contacts (c* back to c_o); with rest_speed, so does a speed over the
    bed above F w(c), however little the grains are sheared. Off, c* is c_o
    everywhere and Eq. (13) is the paper's.

    With dilation_strain > 0, a packing prepared above c_o starts from the
    c* written into 0/cContactOnset by `collapse generate` (its contacts
    carrying the grains above it) and keeps it until sheared: c* relaxes to
    c_o over that shear strain (shear dilation, docs/physics.md). With
    stiff_onset, such a cell carries Eq. (13)'s increment from c*,
    p_se(c) - p_se(c*), with the stiffness Eq. (13) has at c (stiff
    prepared contacts, docs/physics.md).

    With rest_lateral_ratio K_0 < 1 (and dilation_strain > 0), a prepared
    packing carries K_0 times its contact pressure across gravity, the
    geostatic stress it was laid down with, where Eq. (13)'s pressure is
    isotropic; the ratio relaxes to 1 over the dilation strain, as its
    prepared contacts do (lateralRatio(), a history like c*;
    docs/physics.md, "Geostatic stress of a prepared packing").

    peak_friction K_p is the rheology's (granularRheology): the friction
    K_p (c* - c_o) a prepared packing adds to Eq. (14) until its onset has
    relaxed; kept here with the option's other coefficients. With
    peak_strain gamma_p > 0 the packing keeps the share exp(-strain/gamma_p)
    of that peak (peakShare(), a history like c*): the peak of a dense
    packing is lost within a few per cent of shear strain, where its
    prepared onset relaxes over the dilation strain.

    c* is a history: it is written with the fields when the option is on
    and read back on a restart (c_o where absent); so is the lateral ratio
    when below 1 (K_0 where c* > c_o, 1 elsewhere, where absent), and the
    peak's share with peak_strain (1 where absent).

Usage
    In constant/granularProperties (absent: off):
    \verbatim
    settledContacts
    {
        active      yes;
        c_settled   0.5;    // the loosest c at which grains at rest touch
        dilation_strain 0.3; // optional, 0 (off) by default
        rest_shear_factor 30; // optional, 1 by default
        rest_speed  yes;    // optional, no by default
        stiff_onset yes;    // optional, no by default; with dilation_strain
        rest_lateral_ratio 0.6; // optional, 1 (isotropic) by default; with dilation_strain
        peak_friction 8;    // optional, 0 (off) by default; with dilation_strain
        peak_strain 0.05;   // optional, 0 (off) by default; with peak_friction
    }
    \endverbatim

SourceFiles
    settledContacts.C

\*---------------------------------------------------------------------------*/

#ifndef settledContacts_H
#define settledContacts_H

#include "volFields.H"
#include "closures/Parameters.hpp"
#include "closures/SettledContacts.hpp"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class settledContacts Declaration
\*---------------------------------------------------------------------------*/

class settledContacts
{
    // Private data

        const gc::closures::ModelParameters& params_;
        const bool active_;
        const gc::closures::SettledContactParameters coeffs_;

        //- Terminal velocity of one grain (Eq. (21)) [m/s], the exponent
        //- of Eq. (20) and the grain diameter [m]: the rest shear rate
        const scalar ws_;
        const scalar n_;
        const scalar d_;

        //- c*, the onset of each cell's contacts
        volScalarField onset_;

        //- Horizontal over vertical contact pressure: from K_0 in a
        //- prepared packing towards 1 with its shear strain; 1 elsewhere
        volScalarField lateralRatio_;

        //- The share of its peak friction a prepared packing has kept: 1 as
        //- prepared, falling with its shear strain over peak_strain
        volScalarField peakShare_;


    // Private Member Functions

        //- A history field of the option, written and read back when used
        volScalarField history
        (
            const fvMesh& mesh,
            const word& name,
            bool used,
            const dimensionedScalar& initial
        ) const;


public:

    // Constructors

        //- On mesh, from the settledContacts sub-dictionary of dict
        settledContacts
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const gc::closures::Material& material,
            const gc::closures::ModelParameters& params
        );


    // Member Functions

        bool active() const { return active_; }

        //- Updates c* from the concentration, the shear rate D [1/s] and
        //- the solid velocity
        void correct
        (
            const volScalarField& c,
            const scalarField& D,
            const volVectorField& Us
        );

        //- c* of each cell
        const volScalarField& onset() const { return onset_; }

        //- The ratio of horizontal to vertical contact pressure of each cell
        const volScalarField& lateralRatio() const { return lateralRatio_; }

        //- The share of its peak friction each cell has kept
        const volScalarField& peakShare() const { return peakShare_; }

        //- Whether a prepared packing loses its peak over a strain of its own
        bool peakSoftening() const
        {
            return active_ && coeffs_.peakStrain > 0;
        }

        //- Whether any cell's contact pressure is not isotropic
        bool anisotropic() const
        {
            return active_ && coeffs_.restLateralRatio < 1;
        }

        //- The option's coefficients
        const gc::closures::SettledContactParameters& coeffs() const { return coeffs_; }
};


} // End namespace Foam

#endif

// ************************************************************************* //
