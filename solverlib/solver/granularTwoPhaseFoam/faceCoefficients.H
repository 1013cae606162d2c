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
