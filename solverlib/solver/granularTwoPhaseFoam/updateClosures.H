// Closures at the current state: drag (Eqs. (23)-(28), (C.1)) and solid stress
// (Eqs. (13)-(17)), all through the shared closure library.
{
    // Re_p = |u_f - u_s| d / nu_f (Eq. (22))
    const volScalarField Rep(mag(Uf - Us)*material.d/nuF);
    tauP = responseTime->tauP(c, Rep);

    // K = c rho_s / tau_p (Eqs. (2), (4)), with c >= cResidual so that the solid
    // velocity stays tied to the fluid where there is no solid
    K = max(c, cResidual)*rhoS/tauP;
    K.correctBoundaryConditions();

    // What the grains' contacts must carry, per unit volume: their submerged
    // weight less the fluid's support, pore-pressure gradient and drag
    // (Eq. (4)); the friction of partly filled cells takes their load from
    // it (grainFilm, granularRheology::filmFriction)
    const volVectorField grainLoad
    (
        "grainLoad",
        c*(rhoS - rhoF)*g - c*fvc::grad(p_rgh) + K*(Uf - Us)
    );
    rheology.correct(c, Us, grainLoad);
}
