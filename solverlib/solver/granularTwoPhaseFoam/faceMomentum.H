// The face momentum of each phase without the pore pressure and the drag,
// as R . S_f per face, at the current velocities: the face system of
// pEqn.H solves Asf phi_s = R_s - c snGrad(p_d)|S_f| + drag (and the same
// for the fluid), and the mixture predictor reduces the residual of their
// sum. ddtCorr puts the old face flux, not the interpolated old cell
// velocity, in the time derivative: without it the pressure absorbs their
// difference divided by the time step, and spikes (kPa at 2 mm) on the
// short steps that land on write times. How much of it a step keeps:
// fluxMemory.H.

struct phaseFaceForces
{
    surfaceScalarField solid;
    surfaceScalarField fluid;
};

auto faceForcesWithoutPressure = [&]()
{
    return phaseFaceForces
    {
        surfaceScalarField
        (
            "Rs",
            solidFaceValue
            (
                AsfFilms*fvc::flux(constrainHbyA(UsEqn.H()/As, Us, p_rgh)),
                AsfBare*fvc::flux(constrainHbyA(UsEqnBare.H()/AsBare, Us, p_rgh))
            )
          + fvc::interpolate(cEff*rhoS)*faceFluxMemory.ddtCorr(Us, phis)
          + solidBodyForces
        ),
        surfaceScalarField
        (
            "Rf",
            Aff*fvc::flux(constrainHbyA(UfEqn.H()/Af, Uf, p_rgh))
          + fvc::interpolate(alphaF*rhoF)*faceFluxMemory.ddtCorr(Uf, phif)
          + fluidBodyForces
        )
    };
};
