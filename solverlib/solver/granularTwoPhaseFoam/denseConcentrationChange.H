// Largest change of c over the last time step among the cells whose grains
// touched before and after it (packingChange.H): the third time-step limit
// (maxDeltaC, setPhaseDeltaT.H) and the measure of a quiet step.

const scalar denseDeltaC = packingChange(c, rheology.contactOnset(), c0);

Info<< "Dense solid fraction change over the last step: " << denseDeltaC
    << endl;
