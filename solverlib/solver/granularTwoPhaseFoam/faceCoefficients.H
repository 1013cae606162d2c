// Face coefficients of the two momentum equations and of the drag, and the
// 2x2 elimination of the drag on faces (partial elimination):
//   (As + K) u_s - K u_f = R_s,   (Af + K) u_f - K u_s = R_f
//   u_s = [(Af + K) R_s + K R_f] / Det,  u_f = [(As + K) R_f + K R_s] / Det
//   Det = As Af + K (As + Af)  (no cancellation, however large K is)

const volScalarField As("As", UsEqn.A());
const volScalarField Af("Af", UfEqn.A());
const surfaceScalarField Asf("Asf", fvc::interpolate(As));
const surfaceScalarField Aff("Aff", fvc::interpolate(Af));
const surfaceScalarField Kf("Kf", fvc::interpolate(K));
const surfaceScalarField Det("Det", Asf*Aff + Kf*(Asf + Aff));

// Solid face velocity per unit solid face force: with the drag eliminated
const surfaceScalarField solidMobility("solidMobility", (Aff + Kf)/Det);
const surfaceScalarField crossMobility("crossMobility", Kf/Det);
const surfaceScalarField fluidMobility("fluidMobility", (Asf + Kf)/Det);

// Solid face velocity per unit solid face force when the fluid must make
// room for it (c u_s + (1 - c) u_f = 0 across the face): from the 2x2 system,
// u_s = F / [As + Af c^2/(1 - c)^2 + K/(1 - c)^2]. With K large this is the
// Darcy consolidation mobility (1 - c)^2/K, not the mixture's dt/rho: a force
// on the grains of a drag-locked packing moves them only as fast as the fluid
// can seep. It scales the implicit elastic flux of solidMassEqn.H.
const surfaceScalarField consolidationMobility
(
    "consolidationMobility",
    1/(Asf + (Aff*sqr(cf) + Kf)/sqr(1 - cf))
);
