/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::faceReconstruction

Description
    Cell vectors from face fluxes, as fvc::reconstruct computes them:
    inv(sum_f Sf Sf/|Sf|) & sum_f (Sf/|Sf|) phi_f, with the mesh tensor
    inverted once instead of at every call. The mesh does not move, and the
    profile (docs/performance.md) put the four reconstructions of each outer
    iteration at 9 % of the run, most of it in that inverse.

Usage
    \verbatim
    const faceReconstruction reconstruct(mesh);
    Us = reconstruct(phis);
    \endverbatim

SourceFiles
    faceReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef faceReconstruction_H
#define faceReconstruction_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class faceReconstruction Declaration
\*---------------------------------------------------------------------------*/

class faceReconstruction
{
    // Private data

        //- Unit face normals
        const surfaceVectorField SfHat_;

        //- inv(sum_f SfHat Sf) per cell
        const volTensorField inverse_;

public:

    // Constructors

        explicit faceReconstruction(const fvMesh& mesh);


    // Member Functions

        //- The cell vector field of a face flux field
        tmp<volVectorField> operator()(const surfaceScalarField& flux) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
