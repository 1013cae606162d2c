// Pressure and viscosity of the solid phase (Sect. 2.2) and the
// turbulence correlation coefficient alpha (Eq. (7)).
//
// D is the second invariant of the solid strain rate, D = sqrt(D_ij D_ij / 2):
// in simple shear with rate gamma, D = gamma / 2, so that I_i = 2 d D /
// sqrt(c p_s / rho_s) is the usual inertial number. Callers regularise D
// near 0 (the closures take it as given).
#pragma once

#include "Parameters.hpp"

namespace gc::closures {

// Elastic pressure of enduring contacts, Eq. (13) [Pa]; zero for c <= c_o.
double elasticPressure(double c, const ModelParameters& p);

// d p_se / d c of Eq. (13) [Pa]: the stiffness that sets the elastic wave
// speed sqrt(dp/dc / rho_s) and the implicit solid-pressure diffusion.
double elasticPressureDerivative(double c, const ModelParameters& p);

// The concentration at which Eq. (13) gives p_se (the inverse of
// elasticPressure on [c_o, c_rcp]): c_o for p_se <= 0. Throws
// std::domain_error above the pressure at c_rcp.
double elasticConcentration(double pse, const ModelParameters& p);

// Rheological pressure, Eq. (16) [Pa]; requires c < c_c.
double rheologicalPressure(double c, double D, const ModelParameters& p, const Material& m);

// Turbulent pressure of the grains, Eq. (11) [Pa].
double turbulentPressure(double alpha, double k, const Material& m);

// Viscous number I_v = 2 rho_f nu_f D / (c p_s) and inertial number
// I_i = 2 d D / sqrt(c p_s / rho_s) (Sect. 2.2); +inf when c p_s = 0.
double viscousNumber(double c, double ps, double D, const Material& m);
double inertialNumber(double c, double ps, double D, const Material& m);

// I = I_v + a I_i^2 (Trulsson et al. 2012).
double combinedNumber(double c, double ps, double D, const ModelParameters& p, const Material& m);

// Friction coefficient eta(I), Eq. (14): eta_1 at I = 0, eta_2 as I -> inf.
double frictionCoefficient(double I, const ModelParameters& p);

// eta(I) of Eq. (14) at I = I_v + a I_i^2 of (c, p_s, D), written as
// eta_1 + (eta_2 - eta_1) N / (N + I_o c p_s) with I = N / (c p_s): no
// division by c p_s, so no overflow where the solid pressure vanishes (the
// solver runs with floating-point traps on). Requires D > 0.
double frictionCoefficientAt(double c, double ps, double D, const ModelParameters& p,
                             const Material& m);

// Concentration of steady shear at number I, Eq. (15): the law Eq. (16) inverts.
double steadyShearConcentration(double I, const ModelParameters& p);

// Visco-plastic kinematic viscosity, Eq. (17) [m2/s]; requires D > 0.
double viscoPlasticViscosity(double psr, double pse, double eta, double D, const Material& m);

// Turbulent viscosity of the grains, Eq. (12) [m2/s].
double turbulentSolidViscosity(double alpha, double nuFt);

// Correlation of grain and fluid turbulent motion, Eq. (7), with the
// turbulence time scale tau_l = 0.165 k / epsilon.
double turbulenceCorrelation(double tauP, double k, double epsilon, double tauC);

}  // namespace gc::closures
