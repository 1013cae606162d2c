// Divergence detection after a time step: NaN, Courant blow-up or a
// collapsing time step stop the run with a clear message and a non-zero
// exit status (the solid fraction is checked after each of its solves, in
// checkConcentration.H). Also reports the solid mass balance.
{
    const scalar solidVolume = fvc::domainIntegrate(c).value();
    // Relative to the initial solid volume; absolute in a tank without grains
    const scalar massChange =
        (solidVolume - solidVolume0)/(solidVolume0 > 0 ? solidVolume0 : 1);

    Info<< "Solid mass relative change: " << massChange << endl;

    word problem;
    if (!std::isfinite(gSumMag(Us.primitiveField()) + gSumMag(Uf.primitiveField()))
     || !std::isfinite(gSumMag(p_rgh.primitiveField())))
    {
        problem = "NaN or Inf in Us, Uf or p_rgh";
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
