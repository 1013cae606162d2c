// Time-step controls of controlDict: those of OpenFOAM's createTimeControls.H
// plus maxCoDense (Courant limit of the solid where c > c_o; default maxCo),
// maxDeltaC (largest change of c in a step where grains touch,
// packingChange.H; default: no limit) and minDeltaT, under which the run is declared diverged; their
// defaults live in readPhaseTimeControls.H alone.
#include "createTimeControls.H"
scalar maxCoDense, maxDeltaC, minDeltaT;
#include "readPhaseTimeControls.H"
