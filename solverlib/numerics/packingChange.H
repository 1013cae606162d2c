/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Function
    Foam::packingChange

Description
    The largest change of c over the last time step among the cells whose
    grains touched before and after it: c above the onset of their contact
    law, min(c*, c_o), with c* each cell's onset (settledContacts; c_o
    everywhere with the option off, where this is the change of the cells
    above c_o). It is the third time-step limit, maxDeltaC, and the measure
    of a quiet step (packingPimpleControl.H): a packing starts with an
    elastic pressure far above its weight (Eq. (13)), and the outer loop
    lags its fluxes by an iteration, so the step, not the Courant number,
    decides whether a packed row is pushed past c_c (docs/numerics.md,
    "Time step"). Grains that keep the contacts they settled with below
    c_o are as stiff as a packing, and are watched as one. Cells crossing
    the onset are left out: a front filling or emptying a cell is the
    Courant number's business.

Usage
    \verbatim
    const scalar dc = packingChange(c, rheology.contactOnset(), c0);
    \endverbatim

SourceFiles
    packingChange.C

\*---------------------------------------------------------------------------*/

#ifndef packingChange_H
#define packingChange_H

#include "volFields.H"

namespace Foam
{

scalar packingChange
(
    const volScalarField& c,
    const volScalarField& onset,
    const scalar c0
);

} // End namespace Foam

#endif

// ************************************************************************* //
