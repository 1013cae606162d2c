/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Function
    Foam::landingDeltaT

Description
    The largest time step not above a limit that lands exactly on the next
    time the run must hit: a field write (writeControl adjustableRunTime),
    an output of a function object with writeControl adjustableRunTime
    (counted, as OpenFOAM counts them, from the start time), or endTime.

    OpenFOAM's own landing (Time::adjustDeltaT and, for function objects,
    timeControl::adjustTimeStep, which rounds the number of steps left to
    the nearest integer) may stretch a step by up to half, past maxDeltaT
    and past the Courant limit of Sect. 4; this one only shortens steps.
    Set with runTime.setDeltaT(dt, false), so that nothing adjusts it again.

Usage
    \verbatim
    runTime.setDeltaT(landingDeltaT(runTime, min(courantLimited, maxDeltaT)), false);
    \endverbatim

SourceFiles
    timeStepLanding.C

\*---------------------------------------------------------------------------*/

#ifndef timeStepLanding_H
#define timeStepLanding_H

#include "Time.H"

namespace Foam
{

scalar landingDeltaT(const Time& runTime, const scalar maxStep);

} // End namespace Foam

#endif

// ************************************************************************* //
