// Solid mass, Eq. (3): dc/dt + div(c u_s) = 0, conservative and implicit.
// The elastic part of the solid flux, -M_s grad(c p_se) with M_s the
// consolidation mobility of the last pressure solve (faceCoefficients.H), is
// linearised as
// -M_s d(c p_se)/dc grad c, d(c p_se)/dc as a secant on each face (exact at
// the current c), and made implicit in c: a consolidation
// diffusion. This is the advection-diffusion form of Sect. 3; it lifts the
// elastic-wave time-step limit. The advection is vanLeer01 (fvSchemes):
// far less diffusive than upwind, which kept an M-matrix (c >= 0 exactly);
// vanLeer01 lets c dip to -1e-30 in loose runs (docs/numerics.md). The
// optional face-zone compression (packingCompression.H; off by default) is
// implicit and upwind too.
{
    const surfaceScalarField consolidationDiffusivity
    (
        "consolidationDiffusivity",
        upwind<scalar>(mesh, -fvc::snGrad(c*rheology.pse())).interpolate(c)
       *solidFaceMobility*rheology.faceStiffness(c)
    );

    fvScalarMatrix cEqn
    (
        fvm::ddt(c)
      + fvm::div(phisNonElastic, c)
      - fvm::laplacian(consolidationDiffusivity, c)
    );
    if (compression.active())
    {
        cEqn += compression.div(c, Us);
    }
    cEqn.solve();

    Info<< "Solid fraction: min " << gMin(c.primitiveField())
        << ", max " << gMax(c.primitiveField()) << endl;
}
