// Face coefficients of the two momentum equations and of the drag, and the
// 2x2 elimination of the drag on faces (partial elimination):
//   (As + K) u_s - K u_f = R_s,   (Af + K) u_f - K u_s = R_f
//   u_s = [(Af + K) R_s + K R_f] / Det,  u_f = [(As + K) R_f + K R_s] / Det
//   Det = As Af + K (As + Af)  (no cancellation, however large K is)

// The films' friction (momentumEqns.H) is a shear stress on faces across
// gravity: it acts on the velocity components across gravity, so on a
// face's flux in the share filmShare (createFields.H) of the face's normal
// that lies across gravity; the settling of a film (the flux through a face
// across gravity) does not feel it
auto solidFaceValue = [&filmShare]
(
    const tmp<surfaceScalarField>& withFilm,
    const tmp<surfaceScalarField>& bare
)
{
    return filmShare*withFilm + (1 - filmShare)*bare;
};

const volScalarField As("As", UsEqn.A());
const volScalarField AsBare("AsBare", UsEqnBare.A());
const volScalarField Af("Af", UfEqn.A());
// The solid diagonal on faces, with the films' friction and without (pEqn.H
// weighs the two H operators by them), and blended
const surfaceScalarField AsfFilms("AsfFilms", fvc::interpolate(As));
const surfaceScalarField AsfBare("AsfBare", fvc::interpolate(AsBare));
const surfaceScalarField Asf("Asf", solidFaceValue(AsfFilms, AsfBare));
const surfaceScalarField Aff("Aff", fvc::interpolate(Af));
const surfaceScalarField Kf("Kf", fvc::interpolate(K));

// Face velocity of each phase per unit face force, with the drag eliminated,
// for the face diagonals as, af: the standard ones here, the SIMPLEC ones
// in pEqn.H
struct faceMobilities
{
    surfaceScalarField solid;  // solid velocity per solid force
    surfaceScalarField cross;  // each phase's velocity per the other's force
    surfaceScalarField fluid;  // fluid velocity per fluid force
};
auto eliminateDrag = [&Kf](const surfaceScalarField& as, const surfaceScalarField& af)
{
    const surfaceScalarField det(as*af + Kf*(as + af));
    return faceMobilities{(af + Kf)/det, Kf/det, (as + Kf)/det};
};

// Response of the solid and of the fluid face flux to -snGrad(p_d)|S_f|
auto solidPressureResponse = [&cf](const faceMobilities& m)
{
    return m.solid*cf + m.cross*(1 - cf);
};
auto fluidPressureResponse = [&cf](const faceMobilities& m)
{
    return m.fluid*(1 - cf) + m.cross*cf;
};

const faceMobilities mobility(eliminateDrag(Asf, Aff));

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
