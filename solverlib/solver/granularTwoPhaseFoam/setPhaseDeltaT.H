// Adjusts the time step to the Courant limits: maxCo for both phases
// everywhere, maxCoDense for the solid where c > c_o (controlDict), and
// lands on the write and diagnostics times by shortening steps only
// (timeStepLanding.H: OpenFOAM's landing stretched some past both limits).
if (adjustTimeStep)
{
    const scalar factor = min
    (
        maxCo/(CoNum + SMALL),
        maxCoDense/(denseCoNum + SMALL)
    );
    const scalar growth = min(min(factor, 1.0 + 0.1*factor), 1.2);

    runTime.setDeltaT
    (
        landingDeltaT(runTime, min(growth*runTime.deltaTValue(), maxDeltaT)),
        false
    );

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
