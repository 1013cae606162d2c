// Mixture predictor, in residual form. Where the drag locks the phases
// together the slow mode of the iteration is the mixture's: without a
// predictor its viscous operator acts only through UsEqn.H() of the last
// solve, one Jacobi sweep per pressure solve, and the sweep's contraction
// A_visc/(A_visc + rho/dt) tends to 1 as the grid is refined
// (docs/numerics.md). Sum of Eqs. (2) and (4), in which the drag cancels,
// implicit in the solid operator, with the fluid operator's diagonal Af
// standing in for its matrix on the left:
//   L_s(W - u_s) + Af (W - u_s) = r
// with r the mixture's momentum residual at the current state, so that
// W = u_s at convergence: the predictor only moves the velocities the H
// operators act on, and the face system of pEqn.H (SIMPLEC, PIMPLE
// consistent) sets the fluxes. Both phases get the increment W - u_s:
// their slip is kept. (A solid-only predictor, drag implicit against a
// lagged fluid, answers a force with 1/K instead of (1 - c)^2/K and
// diverged in Case 3.) The films' friction acts across gravity only, as
// in the face system: the component along gravity is solved without it.
//
// The residual r (packingPimpleControl.H, predictorResidual) is
//   - cell: the cells', F_s + F_f - L_s(u_s) - L_f(u_f) with the face
//     forces reconstructed, that is L_s(W) + Af W = F_s + F_f + Af u_s -
//     L_f(u_f). Its fixed point is not the face system's: each outer
//     iteration pulls the step back to it, and only the pressure
//     correctors move the answer (docs/numerics.md, "The predictor's
//     residual").
//   - face: a share omega (predictorRelaxation) of the face system's,
//     the sum over both phases of R - c snGrad(p_d)|S_f| - A_f phi
//     (faceMomentum.H), reconstructed. It vanishes where pEqn.H has
//     converged, so the predictor speeds the face system's iteration up
//     instead of competing with it. With the films' friction in the cell
//     operator a whole residual (omega = 1, and 0.7) diverged in Case 2
//     on 2 mm and 0.5 converges it; without the films omega = 1 runs. On
//     1 mm it takes about 3 correctors. Walls take the normal force: their
//     fluxes are given.
{
    const volVectorField UsCurrent("UsCurrent", Us);
    const scalar omega = pimple.faceResidualShare();

    auto faceResidual = [&]()
    {
        const phaseFaceForces R(faceForcesWithoutPressure());
        surfaceScalarField r
        (
            "mixtureFaceResidual",
            omega*(R.solid + R.fluid - snGradPdMagSf - Asf*phis - Aff*phif)
        );
        forAll(mesh.boundary(), patchi)
        {
            if (!mesh.boundary()[patchi].coupled())
            {
                r.boundaryFieldRef()[patchi] = 0;
            }
        }
        return reconstruct(r);
    };

    // The right side: M W = M u_s + r with the face system's residual; the
    // cells' written out, so that each matrix (films or bare) carries its
    // own solid operator's residual
    const volVectorField source
    (
        "mixtureSource",
        omega > 0
      ? faceResidual()
      : reconstruct(solidForces + fluidForces) + Af*UsCurrent - (UfEqn & Uf)
    );
    auto predictor = [&](const tmp<fvVectorMatrix>& M)
    {
        return tmp<fvVectorMatrix>
        (
            omega > 0 ? M() == source + (M() & UsCurrent) : M() == source
        );
    };

    fvVectorMatrix predictorBare(predictor(UsEqnBare + fvm::Sp(Af, Us)));
    if (max(muFilm).value() == 0)
    {
        predictorBare.solve();
    }
    else
    {
        fvVectorMatrix predictorFilms(predictor(UsEqn + fvm::Sp(Af, Us)));
        if (gAxis >= 0)
        {
            solveComponents(predictorBare, labelList({gAxis}));
            solveComponents(predictorFilms, acrossGravity);
        }
        else
        {
            // Gravity along no axis: both solved whole, and projected
            predictorBare.solve();
            const volVectorField alongGravity("alongGravity", gHat*(gHat & Us));
            predictorFilms.solve();
            Us += alongGravity - gHat*(gHat & Us);
            Us.correctBoundaryConditions();
        }
    }
    Uf += Us - UsCurrent;
    Uf.correctBoundaryConditions();
}
