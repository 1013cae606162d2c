/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Function
    Foam::solveComponents

Description
    Solves the segregated system of a vector matrix for some of its
    components only, as fvMatrix::solve solves each of them (the coupling
    between components is explicit, so a component's solution does not
    depend on whether the others are solved); the other components keep
    their values. The mixture predictor (mixturePredictor.H) needs the
    component along gravity from one matrix and those across it from
    another: solving both matrices whole, as OpenFOAM's solve does, doubled
    its cost (docs/performance.md). Components the mesh does not solve (an
    empty direction) are skipped.

    gravityAxis gives the coordinate axis gravity lies along, or -1 when it
    lies along none (a tilted tank), where the components along and across
    gravity are not components of the matrix.

Usage
    \verbatim
    fvVectorMatrix UEqn(...);
    const label axis = gravityAxis(gHat);
    solveComponents(UEqn, labelList({axis}));
    \endverbatim

SourceFiles
    componentSolve.C

\*---------------------------------------------------------------------------*/

#ifndef componentSolve_H
#define componentSolve_H

#include "fvMatrices.H"

namespace Foam
{

void solveComponents(fvVectorMatrix& eqn, const labelList& components);

label gravityAxis(const vector& gHat);

} // End namespace Foam

#endif

// ************************************************************************* //
