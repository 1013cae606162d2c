// Stops the run, as diverged, when the solid fraction leaves [0, c_c) (NaN
// included): checked after every solid mass solve, before the closures see
// a value they are not defined for.
{
    const scalar cMin = gMin(c.primitiveField());
    const scalar cMax = gMax(c.primitiveField());
    if (!std::isfinite(cMin + cMax) || cMin < -1e-6 || cMax >= cc)
    {
        FatalErrorInFunction
            << "run diverged at t = " << runTime.timeName()
            << ": solid fraction outside [0, c_c): min " << cMin << ", max "
            << cMax << " (c_c = " << cc << ")" << exit(FatalError);
    }
}
