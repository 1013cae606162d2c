#include "SolidStress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gc::closures {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double elasticPressure(double c, const ModelParameters& p) {
    // Eq. (13)
    const double excess = std::max(c - p.c0, 0.0);
    const double strain = std::max((c - p.c0) / (p.crcp - p.c0), 0.0);
    return p.K * std::pow(excess, p.chi) * (1.0 + std::sin(strain * kPi - 0.5 * kPi));
}

double elasticPressureDerivative(double c, const ModelParameters& p) {
    if (c <= p.c0) return 0.0;
    // Product rule on Eq. (13), with 1 + sin(x pi - pi/2) = 1 - cos(x pi).
    const double excess = c - p.c0;
    const double span = p.crcp - p.c0;
    const double phase = kPi * excess / span;
    const double power = std::pow(excess, p.chi);
    return p.K * (p.chi * power / excess * (1.0 - std::cos(phase))
                  + power * std::sin(phase) * kPi / span);
}

double elasticConcentration(double pse, const ModelParameters& p) {
    if (!(pse > 0.0)) return p.c0;
    if (pse > elasticPressure(p.crcp, p)) {
        throw std::domain_error("elasticConcentration: p_se above its value at c_rcp (Eq. (13))");
    }
    // Eq. (13) increases monotonically on [c_o, c_rcp]: bisection to round-off.
    double lo = p.c0, hi = p.crcp;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = 0.5 * (lo + hi);
        (elasticPressure(mid, p) < pse ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double rheologicalPressure(double c, double D, const ModelParameters& p, const Material& m) {
    if (!(c < p.cc)) throw std::domain_error("rheologicalPressure: c must be < c_c (Eq. (16))");
    // Eq. (16)
    const double gap = p.cc - c;
    return 2.0 * p.b * p.b * c / (gap * gap)
           * (m.rhoF * m.nuF + 2.0 * p.a * m.rhoS * m.d * m.d * D) * D;
}

double turbulentPressure(double alpha, double k, const Material& m) {
    return 2.0 / 3.0 * m.rhoS * alpha * k;  // Eq. (11)
}

double viscousNumber(double c, double ps, double D, const Material& m) {
    const double weight = c * ps;
    return weight > 0.0 ? 2.0 * m.rhoF * m.nuF * D / weight : kInf;
}

double inertialNumber(double c, double ps, double D, const Material& m) {
    const double weight = c * ps;
    return weight > 0.0 ? 2.0 * m.d * D / std::sqrt(weight / m.rhoS) : kInf;
}

double combinedNumber(double c, double ps, double D, const ModelParameters& p, const Material& m) {
    const double Ii = inertialNumber(c, ps, D, m);
    return viscousNumber(c, ps, D, m) + p.a * Ii * Ii;
}

double frictionCoefficient(double I, const ModelParameters& p) {
    if (I <= 0.0) return p.eta1;
    // Eq. (14); 1 + I_o / I -> 1 as I -> inf
    return p.eta1 + (p.eta2 - p.eta1) / (1.0 + p.I0 / I);
}

double frictionCoefficientAt(double c, double ps, double D, const ModelParameters& p,
                             const Material& m) {
    if (!(D > 0.0)) throw std::domain_error("frictionCoefficientAt: D must be > 0");
    // Numerator of I = I_v + a I_i^2 over the weight c p_s (Sect. 2.2)
    const double N = 2.0 * m.rhoF * m.nuF * D + 4.0 * p.a * m.d * m.d * D * D * m.rhoS;
    return p.eta1 + (p.eta2 - p.eta1) * N / (N + p.I0 * c * ps);  // Eq. (14)
}

double steadyShearConcentration(double I, const ModelParameters& p) {
    return p.cc / (1.0 + p.b * std::sqrt(I));  // Eq. (15)
}

double viscoPlasticViscosity(double psr, double pse, double eta, double D, const Material& m) {
    if (!(D > 0.0)) throw std::domain_error("viscoPlasticViscosity: D must be > 0 (Eq. (17))");
    return (psr + pse) * eta / (2.0 * m.rhoS * D);  // Eq. (17)
}

double turbulentSolidViscosity(double alpha, double nuFt) {
    return alpha * nuFt;  // Eq. (12)
}

double turbulenceCorrelation(double tauP, double k, double epsilon, double tauC) {
    // Eq. (7); without turbulence tau_l -> inf and alpha is set by tau_c.
    const double tauL = epsilon > 0.0 ? 0.165 * k / epsilon : kInf;
    const double tau = std::min(tauL, tauC);
    if (std::isinf(tau)) return 1.0;
    // 1 / (1 + tau_p / tau), written so that the huge tau_p of a grain-free
    // cell (Eq. (24) at c = 0) cannot overflow
    return tau / (tau + tauP);
}

}  // namespace gc::closures
