/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::granularRheology

Description
    Pressure and viscosity of the solid phase (Sect. 2.2 of Lee & Huang), as
    cell fields evaluated with the shared closures: elastic pressure p_se
    (Eq. (13)) and its stiffness d(c p_se)/dc, rheological pressure p_sr
    (Eq. (16)) and the visco-plastic viscosity nu_sv (Eq. (17)) with eta(I)
    (Eq. (14)). Laminar: the turbulent parts p_st, nu_st (Eqs. (11), (12)) are zero.

    On the faces of no-slip walls of the solid (the bed), nu_sv is Eq. (17)
    evaluated at the wall face: with the shear rate of the wall face (the
    wall cell's tangential velocity over its wall distance) and with c p_se
    extrapolated linearly to the wall, so that the bed's shear stress is the
    Coulomb stress eta(I) c p_s of the load the bed carries. These wall
    values are set after the zero-gradient update and are the ones the
    solid stress reads (docs/numerics.md, "Bed friction").

    Grains resting in cells below c_o (a film: grainFilm) have no contact
    pressure of their own in Eq. (13), yet press on what lies under them
    with the load L. filmFriction gives the faces under every cell, and
    the bed, Eq. (17) evaluated with that load as c p_s and the face's
    shear rate: the Coulomb stress eta(I) L. The solver applies it where
    it exceeds the interpolated viscosity, and to the motion across
    gravity only (docs/numerics.md, "Partly filled cells"). With
    "filmFriction { active no; }" Eqs. (13)-(17) are evaluated on the cell
    averages as written, with no friction below c_o.

    With the settled-contacts option on, Eq. (13) is evaluated from the
    onset c* at which each cell's grains came to rest (settledContacts);
    with its rest_lateral_ratio K_0 < 1, a prepared packing carries K_0 p_se
    across gravity until sheared (scaleByElasticFaceShare); with its
    peak_friction K_p > 0, eta(I) of Eq. (14) gains K_p (c* - c_o) where the
    onset is above c_o, in the cells and at the bed (peakFriction), times
    the share of the peak the cell has kept with peak_strain.

    Regularisation (docs/numerics.md): D -> sqrt(D^2 + D_small^2) in Eqs.
    (16)-(17), nu_sv capped at nu_max, and c capped at c_c - c_gap in Eq. (16),
    whose (c_c - c)^-2 is singular at c_c.

Usage
    In constant/granularProperties, besides the Table 1 parameters:
    \verbatim
    D_small 1e-6;   // [1/s]
    nu_max  10;     // [m2/s]
    c_gap   1e-3;   // Eq. (16) is evaluated at min(c, c_c - c_gap)
    settledContacts { active no; c_settled 0.5; }   // optional
    filmFriction { active yes; }                    // optional, on by default
    \endverbatim
    (granularProperties::readRegularisation: defaults and ranges.)

SourceFiles
    granularRheology.C
    granularRheologyFilmFriction.C
    granularRheologyLateral.C

\*---------------------------------------------------------------------------*/

#ifndef granularRheology_H
#define granularRheology_H

#include "volFields.H"
#include "surfaceFields.H"
#include "grainFilm.H"
#include "settledContacts.H"
#include "closures/Parameters.hpp"
#include "closures/Regularisation.hpp"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class granularRheology Declaration
\*---------------------------------------------------------------------------*/

class granularRheology
{
    // Private data

        const gc::closures::Material material_;
        const gc::closures::ModelParameters params_;
        const gc::closures::Regularisation regularisation_;

        //- The onset of each cell's contact law: c_o, or where its grains
        //- settled with the settled-contacts option on
        settledContacts contacts_;

        //- Elastic pressure p_se, Eq. (13) [Pa]
        volScalarField pse_;

        //- Rheological pressure p_sr, Eq. (16) [Pa]
        volScalarField psr_;

        //- d(c p_se)/dc: the stiffness behind the implicit consolidation term [Pa]
        volScalarField cPsePrime_;

        //- Solid kinematic viscosity nu_s = nu_sv, Eq. (17) [m2/s]
        volScalarField nus_;

        //- Loads of the grains resting in cells below c_o
        grainFilm film_;

        //- Whether those loads carry the Coulomb friction of Eq. (17)
        const bool filmFrictionActive_;

        //- The direction of gravity
        const vector gHat_;


    // Private Member Functions

        //- p_sr of Eq. (16), at c capped at c_c - c_gap
        scalar rheologicalPressure(scalar c, scalar D) const;

        //- nu_sv of Eq. (17) with eta(I) of Eq. (14) plus the peak
        //- friction peak, capped at nu_max
        scalar viscosity(scalar c, scalar pse, scalar psr, scalar D, scalar peak) const;

        //- The peak friction of cell celli, from its contacts' onset and
        //- the share of the peak it has kept: 0 unless the settled
        //- contacts' peak_friction is on
        scalar peakFriction(label celli) const;

        //- p_se on the faces of a wall: c p_se extrapolated linearly from
        //- the wall cell and the cell opposite the wall face
        tmp<scalarField> wallElasticPressure(const volScalarField& c, label patchi) const;

        //- nu_sv on the faces of no-slip walls, with the shear rate of the
        //- wall face instead of the wall cell's
        void correctWallViscosity(const volScalarField& c, const volVectorField& Us);

        //- nu_sv of Eq. (17) in simple shear at rate gamma (D = gamma/2),
        //- for grains at c under the elastic pressure pse, with the peak
        //- friction peak
        scalar simpleShearViscosity(scalar c, scalar pse, scalar gamma, scalar peak) const;

        //- Eq. (17) on a face carrying the load L [Pa] of the grains of a
        //- cell at cFilm, sheared at gamma across the face: c rho_s nu_sv
        scalar filmFaceViscosity(scalar cFilm, scalar L, scalar gamma) const;

        //- One side of a face in the film friction: the cell's c, film load
        //- L and solid velocity
        struct filmSide
        {
            scalar c;
            scalar L;
            vector Us;
        };

        //- The film friction on a face of unit normal n (from O to N)
        scalar filmFaceFriction
        (
            const vector& n,
            scalar deltaCoeff,
            const filmSide& O,
            const filmSide& N
        ) const;

        //- The film friction on the faces of a coupled patch, or of a
        //- no-slip wall; the other patches keep zero
        void patchFilmFriction
        (
            const volScalarField& c,
            const volVectorField& Us,
            label patchi,
            scalarField& friction
        ) const;

        //- Shear rate across a face from the jump of the velocity over it,
        //- deltaCoeff the inverse distance: the jump's part along the face
        static scalar tangentialShearRate
        (
            const vector& jump,
            const vector& n,
            scalar deltaCoeff
        );


public:

    // Constructors

        //- On mesh, with the parameters in dict, for material under gravity g
        granularRheology
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const gc::closures::Material& material,
            const vector& g
        );


    // Member Functions

        const gc::closures::ModelParameters& parameters() const
        {
            return params_;
        }

        const gc::closures::Regularisation& regularisation() const
        {
            return regularisation_;
        }

        //- Re-evaluates every field from the concentration, the solid
        //- velocity and the force per unit volume that the grains' contacts
        //- carry (submerged weight less the fluid's support) [N/m3]
        void correct
        (
            const volScalarField& c,
            const volVectorField& Us,
            const volVectorField& grainLoad
        );

        //- d(c p_se)/dc on faces as the secant between the two cells,
        //- (c p_se)_N - (c p_se)_O over c_N - c_O (the tangent where they are
        //- equal): linearised with it, the elastic flux at the current c is
        //- exact even across the column's surface, where c p_se(c) is far
        //- from linear over one cell. With pseDependsOnOnset, the
        //- interpolated tangent where the secant is negative or above both
        //- cells' tangents
        tmp<surfaceScalarField> faceStiffness(const volScalarField& c) const;

        //- Whether p_se depends on each cell's onset as much as on c (the
        //- stiff prepared contacts of settledContacts): the elastic flux is
        //- then its linearisation by faceStiffness plus an explicit
        //- remainder (solidMassEqn.H)
        bool pseDependsOnOnset() const
        {
            return contacts_.active() && contacts_.coeffs().stiffOnset;
        }

        //- Multiplies field by the share of grad(c p_se) each face
        //- carries: with the settled contacts' rest_lateral_ratio K_0 < 1,
        //- less than 1 on faces along gravity in prepared packings
        //- (granularRheologyLateral.C); isotropic, field is left as it is
        void scaleByElasticFaceShare
        (
            const volScalarField& c,
            surfaceScalarField& field
        ) const;

        const volScalarField& pse() const { return pse_; }
        const volScalarField& psr() const { return psr_; }
        const volScalarField& cPsePrime() const { return cPsePrime_; }
        const volScalarField& nus() const { return nus_; }

        //- c* of each cell: where its contact law sets in (c_o unless the
        //- settled-contacts option keeps another)
        const volScalarField& contactOnset() const { return contacts_.onset(); }

        //- c rho_s nu_sv [kg/m/s] on the faces under each cell and on the
        //- no-slip walls, with the load L of grainFilm as c p_s and the
        //- face's shear rate; zero on the faces along gravity and on the
        //- other boundaries
        tmp<surfaceScalarField> filmFriction
        (
            const volScalarField& c,
            const volVectorField& Us
        ) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
