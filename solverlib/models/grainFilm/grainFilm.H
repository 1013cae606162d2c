/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::grainFilm

Description
    The load that grains in cells below c_o (a film) put on what lies under
    them. A cell partly filled with grains (a film on the surface of a
    deposit, the fringe of a front, grains rained out of a suspension) has
    a cell-averaged c below c_o, where Eq. (13) gives no contact pressure
    and Eq. (17) no Coulomb friction; its grains press on the face below
    all the same. The load L at the base of a cell is the part of its own
    grains' weight that their contacts must carry, taken along gravity,
    plus the loads that the film cells above it pass down:

        L = max(0, (f . g_hat) h + L_film above),
        f = c (rho_s - rho_f) g - c grad p_d + K (u_f - u_s)

    with f the solver's force per unit volume on the grains from gravity
    and the fluid (Eq. (4) without the solid stress and inertia) and h the
    cell's thickness along gravity. A suspension whose weight the drag
    carries, or a layer liquefied by its pore pressure, has f . g_hat = 0
    and loads nothing. A film cell passes its L down to the cell below; a
    cell at or above c_o does not: what rests on it reaches further down
    through Eq. (13), so L under a packed cell is its own weight and that
    of the film on it (docs/numerics.md, "Partly filled cells").

    The sum runs down the cells in order of height, once per rank; in
    parallel the loads crossing processor faces are exchanged and the sweep
    repeated until no load changes.

Usage
    \verbatim
    grainFilm film(mesh, g.value());
    film.correct(c, grainLoad, c_o);
    film.load();      // L [Pa]
    \endverbatim

SourceFiles
    grainFilm.C

\*---------------------------------------------------------------------------*/

#ifndef grainFilm_H
#define grainFilm_H

#include "volFields.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class grainFilm Declaration
\*---------------------------------------------------------------------------*/

class grainFilm
{
    // Private data

        //- Unit vector along gravity
        const vector gHat_;

        //- Cells ordered from the highest to the lowest
        const labelList topDown_;

        //- Thickness of each cell along gravity: its volume over half the
        //- projected area of its faces [m]
        const scalarField thickness_;

        //- Load at the base of each cell [Pa]
        volScalarField load_;

        //- What each cell passes down to the cells below: its load if it
        //- is a film cell, zero otherwise [Pa]
        volScalarField passed_;


    // Private Member Functions

        //- One sweep down the cells, the loads passed down across a
        //- processor face taken from the last exchange; returns the largest
        //- change [Pa]
        scalar sweep(const scalarField& ownLoad, const scalarField& film);

        //- The load that the film cells above celli pass down to its top
        //- faces, over the projected area of those faces, with what the
        //- cells across each processor patch pass down [Pa]
        scalar loadFromAbove(label celli, const List<scalarField>& across) const;


public:

    // Constructors

        //- On mesh, with gravity g (its direction is used)
        grainFilm(const fvMesh& mesh, const vector& g);


    // Member Functions

        //- Re-evaluates the loads for concentration c, the force per unit
        //- volume f that the grains' contacts carry, and the concentration
        //- c0 above which Eq. (13) carries them
        void correct(const volScalarField& c, const volVectorField& f, scalar c0);

        //- Load at the base of each cell [Pa]
        const volScalarField& load() const { return load_; }

        //- Unit vector along gravity
        const vector& gravityDirection() const { return gHat_; }
};


} // End namespace Foam

#endif

// ************************************************************************* //
