#include "Turbulence.hpp"

#include "Parameters.hpp"

#include <cmath>

namespace gc::closures {

void validate(const TurbulenceCoupling& t) {
    if (!(t.tauC > 0)) throw ParameterError("tau_c", t.tauC, "> 0");
}

double turbulenceReynolds(double k, double epsilon, double nu) {
    return epsilon > 0.0 ? k * k / (nu * epsilon) : 0.0;
}

double launderSharmaFmu(double Rt) {
    const double s = 1.0 + Rt / 50.0;
    return std::exp(-3.4 / (s * s));
}

double launderSharmaF2(double Rt) {
    return 1.0 - 0.3 * std::exp(-Rt * Rt);
}

double eddyViscosity(double k, double epsilon, double nu, const LaunderSharmaConstants& C) {
    if (!(epsilon > 0.0)) return 0.0;
    return C.Cmu * launderSharmaFmu(turbulenceReynolds(k, epsilon, nu)) * k * k / epsilon;
}

double particleDampingRate(double c, double tauP, double alpha, double rhoS, double rhoF) {
    // Eq. (5): the sink 2 rho_s c (1 - alpha) k / tau_p over rho_f (1 - c)
    return 2.0 * rhoS * c * (1.0 - alpha) / (tauP * rhoF * (1.0 - c));
}

}  // namespace gc::closures
