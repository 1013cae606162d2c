// Adjusts the time step to the Courant limits, maxCo for both phases
// everywhere and maxCoDense for the solid where c > c_o, and to maxDeltaC,
// the largest change of c in a step where the packing is dense
// (controlDict; denseConcentrationChange.H), and lands on the write and
// diagnostics times by shortening steps only (timeStepLanding.H: OpenFOAM's
// landing stretched some past the limits).
if (adjustTimeStep)
{
    const scalar factor = min
    (
        maxCo/(CoNum + SMALL),
        min
        (
            maxCoDense/(denseCoNum + SMALL),
            maxDeltaC/(denseDeltaC + SMALL)
        )
    );
    const scalar growth = min(min(factor, 1.0 + 0.1*factor), 1.2);

    runTime.setDeltaT
    (
        landingDeltaT(runTime, min(growth*runTime.deltaTValue(), maxDeltaT)),
        false
    );

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
