// Settling of one grain and hindered settling (Sect. 2.3.1).
#pragma once

#include "Parameters.hpp"

namespace gc::closures {

// Drag coefficient of a sphere, Eq. (22) (White 2000). Re > 0.
double dragCoefficient(double Re);

// Terminal velocity of one grain in still fluid, Eq. (21), with C_d taken
// at Re_s = w_s d / nu_f (Eq. (22)): the implicit equation is solved by
// bisection, to a relative tolerance of 1e-13.
double terminalVelocity(const Material& m);

// Particle Reynolds number of the terminal velocity, Re_s = w_s d / nu_f.
double settlingReynolds(const Material& m);

// Richardson-Zaki exponent n(Re_s), Eq. (20). The paper prints the middle
// branch as 4.4 Re_s^-0.33; we use Richardson & Zaki's 4.4 Re_s^-0.03,
// which joins 4.65 at Re_s = 0.2 and 4.4 at Re_s = 1 (the printed exponent
// would jump from 4.65 to 7.5): see docs/physics.md.
double richardsonZakiExponent(double Res);

// Hindered settling velocity w = w_s (1 - c)^n, Eq. (19).
double hinderedVelocity(double ws, double c, double n);

}  // namespace gc::closures
