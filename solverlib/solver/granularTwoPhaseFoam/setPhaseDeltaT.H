// Adjusts the time step to the Courant limits, maxCo for both phases
// everywhere and maxCoDense for the solid where c > c_o, and to maxDeltaC,
// the largest change of c in a step where the packing is dense
// (controlDict; denseConcentrationChange.H), and lands on the write and
// diagnostics times by shortening steps only (timeStepLanding.H: OpenFOAM's
// landing stretched some past the limits).
//
// The step grows by at most 20 % a step from the one the limits allowed
// last time (wantedDeltaT), not from the landed one: landing shortens
// steps, and 20 % more than a shortened step may never reach the next
// whole division of the output interval (with outputs every 0.01 s, no
// step could pass 0.002 s, 0.01/5: 0.01/4 is 25 % more). Without landing
// the two are the same.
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

    wantedDeltaT = min
    (
        min
        (
            min(1.0 + 0.1*factor, 1.2)*wantedDeltaT,
            factor*runTime.deltaTValue()
        ),
        maxDeltaT
    );
    runTime.setDeltaT(landingDeltaT(runTime, wantedDeltaT), false);

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
