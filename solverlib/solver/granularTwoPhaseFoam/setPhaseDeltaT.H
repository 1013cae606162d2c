// Adjusts the time step to the Courant limits: maxCo for both phases
// everywhere, maxCoDense for the solid where c > c_o (controlDict).
if (adjustTimeStep)
{
    const scalar factor = min
    (
        maxCo/(CoNum + SMALL),
        maxCoDense/(denseCoNum + SMALL)
    );
    const scalar growth = min(min(factor, 1.0 + 0.1*factor), 1.2);

    runTime.setDeltaT(min(growth*runTime.deltaTValue(), maxDeltaT));

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
