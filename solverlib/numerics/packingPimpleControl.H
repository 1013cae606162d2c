/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::packingPimpleControl

Description
    PIMPLE control whose outer loop follows the packing: nOuterCorrectors
    iterations while a dense packing changes fast, nQuietOuterCorrectors
    once it changes slowly, and which residual the mixture predictor
    reduces.

    The outer iterations undo the lag of the face fluxes behind the solid
    mass equation. That lag decides the run while a packing dilates or
    compacts by a sizeable part of maxDeltaC in a step (the dense column's
    start: with one iteration its top row is pushed to c = 0.584), not
    once it creeps (docs/numerics.md, "Outer correctors"). A step is quiet
    when the largest change of c over the step before it, where grains
    touch (packingChange.H), is below quietDeltaC; the first step of
    a run, or of a restart, is never quiet.

    predictorResidual: the mixture predictor (mixturePredictor.H) reduces
    the cells' momentum residual (cell, with the face forces reconstructed)
    or the face system's of the pressure correctors (face), of which it
    takes the share predictorRelaxation. With the cells' the iteration of
    a step stops where the correctors leave it; with the face system's it
    converges (docs/numerics.md, "The predictor's residual").

Usage
    In system/fvSolution:
    \verbatim
    PIMPLE
    {
        nOuterCorrectors        3;
        nQuietOuterCorrectors   1;      // nOuterCorrectors when absent
        quietDeltaC             5e-5;   // needed with nQuietOuterCorrectors
        predictorResidual       face;   // cell when absent
        predictorRelaxation     0.5;    // needed with face: 0 < share <= 1
    }
    \endverbatim
    and in the solver, before each step:
    \verbatim
    pimple.setDenseChange(denseDeltaC);
    \endverbatim

SourceFiles
    packingPimpleControl.C

\*---------------------------------------------------------------------------*/

#ifndef packingPimpleControl_H
#define packingPimpleControl_H

#include "pimpleControl.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class packingPimpleControl Declaration
\*---------------------------------------------------------------------------*/

class packingPimpleControl
:
    public pimpleControl
{
    // Private data

        //- Outer iterations of a quiet step
        label nQuietCorr_;

        //- Largest change of c over a step, where grains touch, of a quiet step
        scalar quietDeltaC_;

        //- The time index at which the run (or restart) began
        const label startTimeIndex_;

        //- Whether the coming step is quiet
        bool quiet_;

        //- Share of the face system's residual the mixture predictor takes;
        //  0: it takes the cells' residual
        scalar faceResidualShare_;


    // Private Member Functions

        //- Read nQuietOuterCorrectors and quietDeltaC
        void readQuietControls();

        //- Read predictorResidual and predictorRelaxation
        void readPredictorControls();


protected:

    // Protected Member Functions

        //- Read the PIMPLE controls; a quiet step takes nQuietOuterCorrectors
        virtual bool read();


public:

    // Constructors

        //- Construct from the mesh, with the PIMPLE dictionary of fvSolution
        explicit packingPimpleControl(fvMesh& mesh);


    // Member Functions

        //- Outer iterations of a quiet step
        label nQuietCorrPIMPLE() const
        {
            return nQuietCorr_;
        }

        //- Whether the coming step is quiet
        bool quiet() const
        {
            return quiet_;
        }

        //- Share of the face system's residual the mixture predictor
        //  takes; 0 where it takes the cells'
        scalar faceResidualShare() const
        {
            return faceResidualShare_;
        }

        //- Set the coming step's outer iterations from the largest change
        //  of c over the last step where the packing stayed dense
        void setDenseChange(const scalar denseDeltaC);
};


} // End namespace Foam

#endif

// ************************************************************************* //
