/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::packingCompression

Description
    A compression flux that keeps the transition from a packing (c >= c_o)
    to clear fluid narrow, added to the solid mass equation, Eq. (3). It is
    numerical, not part of the paper's model, and off by default: grains
    below c_o at a packing's face have no elastic pressure and no Coulomb
    friction (Eqs. (13), (17)) and fall with the fluid, and the zone they fall
    in is a fixed number of cells wide, so a coarse grid's face erodes
    faster (docs/numerics.md, "Why the coarse column sheds more"; what the
    flux does to Cases 2 and 3: "Compressing the face zone").

    On a face whose downwind cell (towards larger c) lies within
    packing_compression_cells cells of a packed one, the flux is
        phi_c = C |U_s|_f (n_f . S_f) c_up max(1 - c_down/c_o, 0),
    n = grad c/|grad c|: grains move up the gradient of c at the local
    solid speed, the more slowly the fuller the cell they enter, and never
    into a cell at c_o or above. Implicit and upwind in c_up it keeps
    c >= 0; it is conservative, and zero on walls and away from packings.

Usage
    In constant/granularProperties (C = 0, the default, turns it off), read
    with the rest of the regularisation (granularProperties::readRegularisation):
    \verbatim
    packing_compression       1;  // C
    packing_compression_cells 4;  // reach beyond a packed cell (default 4)
    \endverbatim

SourceFiles
    packingCompression.C

\*---------------------------------------------------------------------------*/

#ifndef packingCompression_H
#define packingCompression_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatrices.H"
#include "closures/Regularisation.hpp"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class packingCompression Declaration
\*---------------------------------------------------------------------------*/

class packingCompression
{
    // Private data

        //- C; 0 turns the flux off
        const scalar coefficient_;

        //- c_o of Eq. (13): where a packing begins
        const scalar c0_;

        //- How many cells beyond a packed one the flux reaches
        const label reach_;

        //- Keeps the unit normal finite where grad c vanishes
        const dimensionedScalar deltaN_;


    // Private Member Functions

        //- 1 in cells within reach_ cells of one with c >= c_o (across
        //- processor boundaries too), 0 elsewhere
        tmp<volScalarField> nearPacking(const volScalarField& c) const;


public:

    // Constructors

        //- With C and its reach from the (validated) regularisation
        packingCompression
        (
            const gc::closures::Regularisation& regularisation,
            scalar c0,
            const fvMesh& mesh
        );


    // Member Functions

        bool active() const
        {
            return coefficient_ > 0;
        }

        //- The implicit compression term of the solid mass equation
        tmp<fvScalarMatrix> div(const volScalarField& c, const volVectorField& Us) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
