// Time-step controls of controlDict: those of OpenFOAM's createTimeControls.H
// plus maxCoDense (Courant limit of the solid where c > c_o; default maxCo)
// and minDeltaT, under which the run is declared diverged.
#include "createTimeControls.H"
scalar maxCoDense = runTime.controlDict().lookupOrDefault<scalar>("maxCoDense", maxCo);
scalar minDeltaT = runTime.controlDict().lookupOrDefault<scalar>("minDeltaT", 1e-9);
