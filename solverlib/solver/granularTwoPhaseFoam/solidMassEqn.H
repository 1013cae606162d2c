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
// Where p_se also depends on each cell's onset (stiff prepared contacts),
// the face stiffness is a tangent, and the rest of the elastic flux at the
// current c is added explicitly: exact once the outer iterations agree.
// The mobility carries each face's share of the elastic force
// (faceForces.H).
{
    const volScalarField cPse(c*rheology.pse());
    surfaceScalarField consolidationMobility
    (
        upwind<scalar>(mesh, -fvc::snGrad(cPse)).interpolate(c)*solidFaceMobility
    );
    rheology.scaleByElasticFaceShare(c, consolidationMobility);
    const surfaceScalarField stiffness(rheology.faceStiffness(c));
    const surfaceScalarField consolidationDiffusivity
    (
        "consolidationDiffusivity",
        consolidationMobility*stiffness
    );

    fvScalarMatrix cEqn
    (
        fvm::ddt(c)
      + fvm::div(phisNonElastic, c)
      - fvm::laplacian(consolidationDiffusivity, c)
    );
    if (rheology.pseDependsOnOnset())
    {
        cEqn -= fvc::div
        (
            consolidationMobility
           *(fvc::snGrad(cPse) - stiffness*fvc::snGrad(c))*mesh.magSf()
        );
    }
    if (compression.active())
    {
        cEqn += compression.div(c, Us);
    }
    cEqn.solve();

    Info<< "Solid fraction: min " << gMin(c.primitiveField())
        << ", max " << gMax(c.primitiveField()) << endl;
}
