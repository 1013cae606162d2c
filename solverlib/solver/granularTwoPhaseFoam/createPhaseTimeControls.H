// Time-step controls of controlDict: those of OpenFOAM's createTimeControls.H
// plus maxCoDense (Courant limit of the solid where c > c_o; default maxCo),
// maxDeltaC (largest change of c in a step where c > c_o; default: no
// limit) and minDeltaT, under which the run is declared diverged.
#include "createTimeControls.H"
scalar maxCoDense = runTime.controlDict().lookupOrDefault<scalar>("maxCoDense", maxCo);
scalar maxDeltaC = runTime.controlDict().lookupOrDefault<scalar>("maxDeltaC", GREAT);
scalar minDeltaT = runTime.controlDict().lookupOrDefault<scalar>("minDeltaT", 1e-9);
