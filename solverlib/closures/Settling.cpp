#include "Settling.hpp"

#include <cmath>
#include <stdexcept>

namespace gc::closures {

double dragCoefficient(double Re) {
    if (!(Re > 0.0)) throw std::domain_error("dragCoefficient: Re must be > 0");
    return 24.0 / Re + 6.0 / (1.0 + std::sqrt(Re)) + 0.4;  // Eq. (22)
}

double terminalVelocity(const Material& m) {
    validate(m);
    const double reducedGravity = m.g * (m.rhoS - m.rhoF) / m.rhoF;
    // Eq. (21) squared: w^2 C_d(w d / nu) = 4 d g' / 3. The left side grows
    // monotonically with w, and C_d > 24/Re bounds w by the Stokes velocity.
    const auto residual = [&](double w) {
        return w * w * dragCoefficient(w * m.d / m.nuF) - 4.0 * m.d * reducedGravity / 3.0;
    };
    double lo = 0.0;
    double hi = reducedGravity * m.d * m.d / (18.0 * m.nuF);
    while (hi - lo > 1e-13 * hi) {
        const double mid = 0.5 * (lo + hi);
        (mid > 0.0 && residual(mid) > 0.0 ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
}

double settlingReynolds(const Material& m) { return terminalVelocity(m) * m.d / m.nuF; }

double richardsonZakiExponent(double Res) {
    if (!(Res >= 0.0)) throw std::domain_error("richardsonZakiExponent: Re_s must be >= 0");
    // Eq. (20)
    if (Res < 0.2) return 4.65;
    if (Res < 1.0) return 4.4 * std::pow(Res, -0.03);
    if (Res < 500.0) return 4.4 * std::pow(Res, -0.1);
    return 2.4;
}

double hinderedVelocity(double ws, double c, double n) {
    return ws * std::pow(1.0 - c, n);  // Eq. (19)
}

}  // namespace gc::closures
