// Solid mass, Eq. (3): dc/dt + div(c u_s) = 0, conservative and implicit.
// The elastic part of grad(c p_s) in the solid flux is made implicit in c:
// with grad(c p_se) ~ d(c p_se)/dc grad c, the flux gains
// -c_f M_s d(c p_se)/dc snGrad(c), M_s the solid face mobility of the last
// pressure solve; the explicit share already in phis is removed, so that at
// convergence only the implicit one remains. This is the advection-diffusion form of Sect. 3
// and lifts the elastic-wave time-step limit (docs/numerics.md).
{
    const surfaceScalarField consolidationDiffusivity
    (
        "consolidationDiffusivity",
        fvc::interpolate(c)*solidFaceMobility*fvc::interpolate(rheology.cPsePrime())
    );
    const volScalarField cPrev("cPrev", c);

    fvScalarMatrix cEqn
    (
        fvm::ddt(c)
      + fvm::div(phis, c)
      - fvm::laplacian(consolidationDiffusivity, c)
     ==
      - fvc::laplacian(consolidationDiffusivity, cPrev)
    );
    cEqn.solve();

    Info<< "Solid fraction: min " << gMin(c.primitiveField())
        << ", max " << gMax(c.primitiveField()) << endl;
}
