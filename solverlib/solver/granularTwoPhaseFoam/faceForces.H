// The forces that act through faces (C-grid like, so that gravity, the
// pore pressure and the solid pressure balance exactly at rest), as
// F . S_f per face: Eq. (4): c (rho_s - rho_f) g - c grad p_d - grad(c p_s);
// Eq. (2): -(1 - c) grad p_d. (p_d = p_f - rho_f g.x absorbs rho_f g.)

const surfaceScalarField cf("cf", fvc::interpolate(c));
const surfaceScalarField snGradPdMagSf(fvc::snGrad(p_rgh)*mesh.magSf());

// The elastic part of grad(c p_s), kept apart: solidMassEqn.H treats it
// implicitly in c
const surfaceScalarField elasticForces
(
    "elasticForces",
    -fvc::snGrad(c*rheology.pse())*mesh.magSf()
);

// Without the pore pressure: the part pEqn.H keeps explicit
const surfaceScalarField solidBodyForces
(
    "solidBodyForces",
    cf*(rhoS - rhoF)*(g & mesh.Sf())
  - fvc::snGrad(c*rheology.psr())*mesh.magSf()
  + elasticForces
);
const surfaceScalarField solidForces("solidForces", solidBodyForces - cf*snGradPdMagSf);
const surfaceScalarField fluidForces("fluidForces", -(1 - cf)*snGradPdMagSf);
