// Pore pressure and face fluxes. With the drag eliminated on faces
// (faceCoefficients.H), the flux of each phase is linear in snGrad(p_d);
// the mixture flux c u_s + (1 - c) u_f must be divergence-free (sum of
// Eqs. (1) and (3) for incompressible phases), which gives the pressure
// equation (SIMPLEC with the mixture predictor of mixturePredictor.H). Cell
// velocities are reconstructed from the face fluxes.
{
    const phaseFaceForces R(faceForcesWithoutPressure());

    surfaceScalarField phisStar("phisStar", mobility.solid*R.solid + mobility.cross*R.fluid);
    surfaceScalarField phifStar("phifStar", mobility.fluid*R.fluid + mobility.cross*R.solid);

    // Response of each phase's flux to -snGrad(p_d)|S_f|
    const surfaceScalarField DsStandard(solidPressureResponse(mobility));
    const surfaceScalarField DfStandard(fluidPressureResponse(mobility));
    surfaceScalarField Ds("Ds", DsStandard);
    surfaceScalarField Df("Df", DfStandard);

    if (pimple.consistent())
    {
        // SIMPLEC: the change of p_d from the predictor's acts through the
        // diagonals without their neighbour sums, as if the neighbours moved
        // with the cell (they do, under the implicit viscous operator of the
        // predictor); the predictor's p_d keeps the full diagonals
        const faceMobilities simplec
        (
            eliminateDrag
            (
                solidFaceValue
                (
                    fvc::interpolate(As - UsEqn.H1()),
                    fvc::interpolate(AsBare - UsEqnBare.H1())
                ),
                fvc::interpolate(Af - UfEqn.H1())
            )
        );
        Ds = solidPressureResponse(simplec);
        Df = fluidPressureResponse(simplec);
        phisStar += (Ds - DsStandard)*snGradPdMagSf;
        phifStar += (Df - DfStandard)*snGradPdMagSf;
    }
    const surfaceScalarField Dp("Dp", cf*Ds + (1 - cf)*Df);

    // Closed walls: the boundary fluxes are those of the velocity conditions.
    // Processor faces are interior faces split between ranks: they keep the
    // face-system fluxes, or a parallel run would differ from a serial one.
    forAll(mesh.boundary(), patchi)
    {
        if (mesh.boundary()[patchi].coupled())
        {
            continue;
        }
        phisStar.boundaryFieldRef()[patchi] =
            Us.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi];
        phifStar.boundaryFieldRef()[patchi] =
            Uf.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi];
    }

    const surfaceScalarField phiStar("phiStar", cf*phisStar + (1 - cf)*phifStar);

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dp, p_rgh) == fvc::div(phiStar)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve();

        if (pimple.finalNonOrthogonalIter())
        {
            const surfaceScalarField gradPdFlux(pEqn.flux()/Dp);
            phis = phisStar - Ds*gradPdFlux;
            phif = phifStar - Df*gradPdFlux;
        }
    }

    Us = reconstruct(phis);
    Us.correctBoundaryConditions();
    Uf = reconstruct(phif);
    Uf.correctBoundaryConditions();

    // For the next solid mass solve: the consolidation mobility, and the
    // solid flux without its (so estimated) elastic share
    solidFaceMobility = consolidationMobility;
    if (pimple.consistent())
    {
        // The pressure increment acts through other diagonals than the
        // forces, so the solid flux answers a solid force F (with c u_s +
        // (1 - c) u_f = 0 across the face) by Ms F - Ds DsStandard F / Dp;
        // with the standard diagonals this is consolidationMobility exactly
        // (kept there: its closed form does not cancel), and the elastic
        // share taken out below must be this one, or the rest of it lands,
        // explicit, in phisNonElastic
        solidFaceMobility = mobility.solid - Ds*DsStandard/Dp;
    }
    phisNonElastic = phis - solidFaceMobility*elasticForces;

    p = p_rgh + rhoF*(g & mesh.C());
}
