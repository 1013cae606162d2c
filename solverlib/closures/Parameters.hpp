// Model parameters of Lee & Huang (two-phase model for submarine granular
// flows), with the defaults of their Table 1, and the material properties of
// their Table 2. Plain C++17: shared by the OpenFOAM solver, the CLI and the
// unit tests.
#pragma once

#include <stdexcept>
#include <string>

namespace gc::closures {

// A parameter outside its allowed range; the message names the parameter,
// the value seen and the allowed range.
class ParameterError : public std::invalid_argument {
public:
    ParameterError(const std::string& name, double value, const std::string& allowed);
    const std::string& name() const { return name_; }
    const std::string& allowed() const { return allowed_; }  // "> 0", "0 < c_o < c_c (0.585)", ...

private:
    std::string name_;
    std::string allowed_;
};

// Properties of the fluid and the grains (Table 2).
struct Material {
    double rhoF = 1010.0;   // fluid density [kg/m3]
    double nuF = 1.2e-5;    // fluid kinematic viscosity [m2/s]
    double rhoS = 2500.0;   // grain density [kg/m3]
    double d = 225e-6;      // grain diameter [m]
    double g = 9.81;        // gravity magnitude [m/s2]

    // Scale of every tau_p model: tau_p = tau_p* rho_s d^2 / (rho_f nu_f).
    double responseTimeScale() const { return rhoS * d * d / (rhoF * nuF); }
};

// Coefficients of the particle-response-time models (Sect. 2.3).
struct ResponseTimeParameters {
    double n = 4.65;      // Richardson-Zaki exponent, Eq. (20) for Re_s < 0.2
    double aE = 5000.0;   // Engelund linear coefficient, Eq. (24)
    double bE = 3.6;      // Engelund quadratic coefficient, Eq. (24)
    double cm = 0.55;     // Camenen's maximum concentration, Eq. (25): c_m = c_o
};

// Solid-phase pressure and rheology (Sect. 2.2) and turbulence coupling
// (Sect. 2.1): Table 1.
struct ModelParameters {
    double a = 0.11;       // weight of the inertial number in I = I_v + a I_i^2
    double b = 2.0;        // Eq. (15), (16)
    double I0 = 0.1;       // I_o in Eq. (14)
    double eta1 = 0.43;    // Eq. (14), tan of the angle of repose
    double eta2 = 0.82;    // Eq. (14)
    double c0 = 0.55;      // c_o in Eq. (13): onset of enduring contacts
    double cc = 0.585;     // c_c in Eq. (15), (16): critical concentration
    double crcp = 0.64;    // c_rcp in Eq. (13): random close packing
    double K = 1e8;        // Eq. (13) [Pa]
    double chi = 1.5;      // Eq. (13)
    double Ce3 = 1.0;      // C_e3 in Eq. (6)
    double sigmaC = 1.0;   // sigma_c in Eqs. (2), (4)-(6)
    ResponseTimeParameters tauP;
};

// Throw ParameterError for the first value out of range or inconsistent.
void validate(const Material& m);
void validate(const ResponseTimeParameters& p);
void validate(const ModelParameters& p);

}  // namespace gc::closures
