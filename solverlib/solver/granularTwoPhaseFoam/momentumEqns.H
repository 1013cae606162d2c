// Momentum of each phase, Eqs. (2) and (4), per unit volume and without
// the drag exchange, the pore-pressure gradient, gravity and the solid
// pressure: those act on faces in pEqn.H, where the drag is made implicit
// for both phases at once (partial elimination). Fluid stress with the
// eddy viscosity nu_ft, solid stress with nu_s = nu_sv + nu_st (Eq. (12)).

const volScalarField cEff("cEff", max(c, cResidual));
const volScalarField alphaF("alphaF", 1 - c);

// Correlation of grain and fluid turbulence, Eq. (7): for nu_st here and
// p_st in faceForces.H
const volScalarField alphaTurbulence(turbulence->correlation(tauP));

// c T^s with T^s of Eq. (9): mu_s = c rho_s nu_s
const volScalarField muS("muS", c*rhoS*(rheology.nus() + turbulence->nust(alphaTurbulence)));
const volScalarField muF("muF", alphaF*rhoF*(nuF + turbulence->nut()));

fvVectorMatrix UsEqnBare
(
    cEff()*rhoS*(fvm::ddt(Us) + fvm::div(phis, Us) - fvm::Sp(fvc::div(phis), Us))
  - fvm::laplacian(muS, Us)
  - fvc::div(muS*dev2(T(fvc::grad(Us))))
);

// The face under a cell, and the bed, carry at least the Coulomb friction
// of the load of the cell's grains and of the film of grains below c_o
// resting on them (granularRheology::filmFriction): the excess over the
// interpolated mu_s, as a matrix of its own, because it is a shear stress
// on faces across gravity and must not hold a film up against its weight
// (faceCoefficients.H applies it to the fluxes across gravity only)
const surfaceScalarField muFilm
(
    "muFilm",
    max
    (
        rheology.filmFriction(c, Us) - fvc::interpolate(muS),
        dimensionedScalar("zero", dimDynamicViscosity, 0)
    )
);
fvVectorMatrix UsEqn(UsEqnBare - fvm::laplacian(muFilm, Us));

fvVectorMatrix UfEqn
(
    alphaF()*rhoF*(fvm::ddt(Uf) + fvm::div(phif, Uf) - fvm::Sp(fvc::div(phif), Uf))
  - fvm::laplacian(muF, Uf)
  - fvc::div(muF*dev2(T(fvc::grad(Uf))))
);

UsEqnBare.relax();
UsEqn.relax();
UfEqn.relax();

// Face forces other than drag, per face: F . S_f [N]
#include "faceForces.H"
