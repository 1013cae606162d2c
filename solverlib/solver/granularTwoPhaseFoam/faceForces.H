// The forces that act through faces (C-grid like, so that gravity, the
// pore pressure and the solid pressure balance exactly at rest), as
// F . S_f per face: Eq. (4): c (rho_s - rho_f) g - c grad p_d - grad(c p_s)
// plus the turbulent dispersion; Eq. (2): -(1 - c) grad p_d minus the
// dispersion. (p_d = p_f - rho_f g.x absorbs rho_f g.)

const surfaceScalarField cf("cf", fvc::interpolate(c));
const surfaceScalarField snGradPdMagSf(fvc::snGrad(p_rgh)*mesh.magSf());

// The elastic part of grad(c p_s), kept apart: solidMassEqn.H treats it
// implicitly in c. Each face carries its share of it: 1, or less along
// gravity in a prepared packing that keeps its geostatic ratio K
// (granularRheology::scaleByElasticFaceShare; nothing to do when isotropic)
surfaceScalarField elasticForces("elasticForces", -fvc::snGrad(c*rheology.pse()));
rheology.scaleByElasticFaceShare(c, elasticForces);
elasticForces *= mesh.magSf();

// Turbulent dispersion on the solid, Eq. (4); the fluid gets the opposite,
// Eq. (2). Zero when laminar.
const surfaceScalarField dispersion(turbulence->dispersion(tauP));

// Without the pore pressure: the parts pEqn.H keeps explicit. The solid
// pressure is p_sr + p_se + p_st (Eqs. (16), (13), (11)).
const surfaceScalarField solidBodyForces
(
    "solidBodyForces",
    cf*(rhoS - rhoF)*(g & mesh.Sf())
  - fvc::snGrad(c*(rheology.psr() + turbulence->pst(alphaTurbulence)))*mesh.magSf()
  + elasticForces
  + dispersion
);
const surfaceScalarField fluidBodyForces("fluidBodyForces", -dispersion);
const surfaceScalarField solidForces("solidForces", solidBodyForces - cf*snGradPdMagSf);
const surfaceScalarField fluidForces("fluidForces", fluidBodyForces - (1 - cf)*snGradPdMagSf);
