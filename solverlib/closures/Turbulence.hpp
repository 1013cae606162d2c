// The fluid's low-Reynolds-number k-epsilon model (Sect. 2.1, Eqs. (5)-(6)):
// Launder & Sharma (1974) in the "epsilon tilde" form, with the paper's
// particle terms. Plain functions of doubles, shared by the solver's model
// (fluidTurbulence/LaunderSharma) and the tests.
#pragma once

namespace gc::closures {

// The coupling of the grains to the fluid's turbulence, Eq. (7).
struct TurbulenceCoupling {
    double tauC = 1e30;  // collision time scale [s]; the default: collisions never limit alpha
};

// Throws ParameterError ("tau_c") unless tauC > 0.
void validate(const TurbulenceCoupling& t);

// Launder-Sharma constants (the paper keeps them, Sect. 2.1).
struct LaunderSharmaConstants {
    double Cmu = 0.09;
    double C1 = 1.44;
    double C2 = 1.92;
};

// Turbulence Reynolds number R_t = k^2 / (nu epsilon); 0 when epsilon = 0.
double turbulenceReynolds(double k, double epsilon, double nu);

// Damping of the eddy viscosity, f_mu = exp(-3.4 / (1 + R_t / 50)^2).
double launderSharmaFmu(double Rt);

// Damping of the destruction of epsilon, f_2 = 1 - 0.3 exp(-R_t^2).
double launderSharmaF2(double Rt);

// Eddy viscosity nu_ft = C_mu f_mu k^2 / epsilon [m2/s]; 0 when epsilon = 0.
double eddyViscosity(double k, double epsilon, double nu, const LaunderSharmaConstants& C = {});

// Rate [1/s] at which the drag correlation term of Eq. (5),
// 2 rho_s c (1 - alpha) k / tau_p, removes k from rho_f (1 - c) k.
double particleDampingRate(double c, double tauP, double alpha, double rhoS, double rhoF);

}  // namespace gc::closures
