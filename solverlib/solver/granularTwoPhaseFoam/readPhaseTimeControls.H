// Re-reads the controls of createPhaseTimeControls.H (controlDict may change
// during a run).
#include "readTimeControls.H"
maxCoDense = runTime.controlDict().lookupOrDefault<scalar>("maxCoDense", maxCo);
maxDeltaC = runTime.controlDict().lookupOrDefault<scalar>("maxDeltaC", GREAT);
minDeltaT = runTime.controlDict().lookupOrDefault<scalar>("minDeltaT", 1e-9);
