// Divergence detection: NaN, concentration outside [0, c_c), Courant
// blow-up or a collapsing time step stop the run with a clear message and a
// non-zero exit status. Also reports the solid mass balance.
{
    const scalar cMin = gMin(c.primitiveField());
    const scalar cMax = gMax(c.primitiveField());
    const scalar solidVolume = fvc::domainIntegrate(c).value();
    const scalar massChange = (solidVolume - solidVolume0)/solidVolume0;

    Info<< "Solid mass relative change: " << massChange << endl;

    word problem;
    if (!std::isfinite(cMin + cMax) || !std::isfinite(gSumMag(Us.primitiveField()))
     || !std::isfinite(gSumMag(p_rgh.primitiveField())))
    {
        problem = "NaN or Inf in c, Us or p_rgh";
    }
    else if (cMin < -1e-6 || cMax >= cc)
    {
        problem = "solid fraction outside [0, c_c): min " + Foam::name(cMin)
            + ", max " + Foam::name(cMax) + " (c_c = " + Foam::name(cc) + ")";
    }
    else if (CoNum > 10*maxCo)
    {
        problem = "Courant number " + Foam::name(CoNum) + " above 10 maxCo";
    }
    else if (adjustTimeStep && runTime.deltaTValue() < minDeltaT)
    {
        problem = "time step " + Foam::name(runTime.deltaTValue())
            + " below minDeltaT " + Foam::name(minDeltaT);
    }

    if (!problem.empty())
    {
        FatalErrorInFunction
            << "run diverged at t = " << runTime.timeName() << ": " << problem
            << exit(FatalError);
    }
}
