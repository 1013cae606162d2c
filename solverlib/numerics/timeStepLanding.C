#include "timeStepLanding.H"

#include <cmath>

namespace
{

// Time from `elapsed` to the next multiple of `interval` (a whole interval
// when `elapsed` is on one, to round-off)
Foam::scalar timeToNextMultiple(const Foam::scalar elapsed, const Foam::scalar interval)
{
    const Foam::scalar left = interval - std::fmod(elapsed, interval);
    return left < 1e-9*interval ? left + interval : left;
}

bool adjustable(const Foam::dictionary& dict)
{
    const Foam::word control(dict.lookupOrDefault<Foam::word>("writeControl", "timeStep"));
    return control == "adjustableRunTime" || control == "adjustable";
}

} // End anonymous namespace


Foam::scalar Foam::landingDeltaT(const Time& runTime, const scalar maxStep)
{
    const dictionary& controls = runTime.controlDict();
    const scalar elapsed = runTime.value() - runTime.startTime().value();

    scalar next = runTime.endTime().value() - runTime.value();
    if (adjustable(controls))
    {
        next = min(next, timeToNextMultiple(elapsed, controls.get<scalar>("writeInterval")));
    }
    const dictionary& functions = controls.subOrEmptyDict("functions");
    forAllConstIters(functions, iter)
    {
        if (iter().isDict() && adjustable(iter().dict()))
        {
            next = min
            (
                next,
                timeToNextMultiple(elapsed, iter().dict().get<scalar>("writeInterval"))
            );
        }
    }

    if (next <= 0)
    {
        return maxStep;
    }
    // The fewest equal steps to `next`, none above maxStep (1e-9: a step
    // that already divides `next` is kept, not split for round-off)
    const scalar steps = std::ceil(next/maxStep*(1 - 1e-9));
    return next/max(steps, scalar(1));
}


// ************************************************************************* //
