#include "ResponseTime.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gc::closures {

namespace {

struct NamedModel {
    const char* name;
    ResponseTimeModel model;
    const char* equation;
    const char* openFoamType;  // the particleResponseTime model's TypeName
};

constexpr NamedModel kModels[] = {
    {"rz", ResponseTimeModel::RichardsonZaki, "Eq. (23)", "RichardsonZaki"},
    {"engelund", ResponseTimeModel::Engelund, "Eq. (24)", "Engelund"},
    {"new", ResponseTimeModel::LeeHuang, "Eq. (27)", "LeeHuang"},
    {"c1", ResponseTimeModel::LeeHuangPiecewise, "Eq. (C.1)", "LeeHuangPiecewise"},
};

const NamedModel& entryOf(ResponseTimeModel model) {
    for (const auto& m : kModels) {
        if (m.model == model) return m;
    }
    throw std::logic_error("unnamed ResponseTimeModel");
}

// Left side minus right side of Eq. (28).
double camenenMinusEngelund(double c, double Re, const ResponseTimeParameters& p) {
    return tauPStarCamenen(c, Re, p) - tauPStarEngelund(c, Re, p.aE, p.bE);
}

double bisect(double lo, double hi, double Re, const ResponseTimeParameters& p) {
    const bool risingAtLo = camenenMinusEngelund(lo, Re, p) < 0.0;
    for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((camenenMinusEngelund(mid, Re, p) < 0.0) == risingAtLo ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

ResponseTimeModel parseResponseTimeModel(const std::string& name) {
    for (const auto& m : kModels) {
        if (name == m.name) return m.model;
    }
    throw std::invalid_argument(fmt::format("unknown tau_p model '{}': valid models are {}", name,
                                            fmt::join(responseTimeModelNames(), ", ")));
}

std::string toString(ResponseTimeModel model) { return entryOf(model).name; }

std::string equationOf(ResponseTimeModel model) { return entryOf(model).equation; }

std::string openFoamTypeOf(ResponseTimeModel model) { return entryOf(model).openFoamType; }

const std::vector<std::string>& responseTimeModelNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto& m : kModels) v.emplace_back(m.name);
        return v;
    }();
    return names;
}

double settlingDragDenominator(double Re) {
    return 18.0 + (4.5 / (1.0 + std::sqrt(Re)) + 0.3) * Re;
}

double tauPStarRichardsonZaki(double c, double Re, double n) {
    return std::pow(1.0 - c, n - 2.0) / settlingDragDenominator(Re);  // Eq. (23)
}

double tauPStarEngelund(double c, double Re, double aE, double bE) {
    // Eq. (24); at c = Re_p = 0 it is infinite (no drag): kept finite and
    // huge, so that floating-point traps in the solver do not fire.
    return 1.0 / std::max(aE * c * c + bE * Re, std::numeric_limits<double>::min());
}

double tauPStarCamenen(double c, double Re, const ResponseTimeParameters& p) {
    // Eq. (26): Camenen's hindrance (Eq. (25)) in place of Eq. (19)
    const double hindrance = std::pow(std::max(1.0 - c / p.cm, 0.0), p.cm);
    return std::pow(1.0 - c, p.n - 3.0) * hindrance / settlingDragDenominator(Re);
}

std::vector<double> criticalConcentrations(double Re, const ResponseTimeParameters& p) {
    // Scan for sign changes, then bisect each; c starts above 0 so that
    // Eq. (24) stays finite at Re = 0.
    constexpr int kIntervals = 4000;
    std::vector<double> roots;
    double cPrev = 1e-9 * p.cm;
    double fPrev = camenenMinusEngelund(cPrev, Re, p);
    for (int i = 1; i <= kIntervals; ++i) {
        const double c = p.cm * i / kIntervals;
        const double f = camenenMinusEngelund(c, Re, p);
        if ((fPrev < 0.0) != (f < 0.0)) roots.push_back(bisect(cPrev, c, Re, p));
        cPrev = c;
        fPrev = f;
    }
    return roots;
}

double criticalConcentration(double Re, const ResponseTimeParameters& p) {
    // The largest root (Appendix C): walk down from c_m, where Eq. (26)
    // vanishes below Eq. (24), to the first point where Eq. (26) is larger.
    constexpr double kStep = 1e-3;
    for (double hi = p.cm; hi > 0.0; hi -= kStep) {
        const double lo = std::max(hi - kStep, 1e-9 * p.cm);
        if (camenenMinusEngelund(lo, Re, p) >= 0.0) return bisect(lo, hi, Re, p);
    }
    throw std::domain_error(fmt::format(
        "Eq. (28) has no root for Re_p = {:g}, a_E = {:g}, b_E = {:g}, c_m = {:g}", Re, p.aE,
        p.bE, p.cm));
}

double tauPStarLeeHuang(double c, double Re, const ResponseTimeParameters& p) {
    // Eq. (27)
    return c < criticalConcentration(Re, p) ? tauPStarCamenen(c, Re, p)
                                            : tauPStarEngelund(c, Re, p.aE, p.bE);
}

double tauPStarPiecewise(double c, double Re, const ResponseTimeParameters& p) {
    // Eq. (C.1)
    const double camenen = tauPStarCamenen(c, Re, p);
    if (c < 0.5) return camenen;
    return std::max(camenen, tauPStarEngelund(c, Re, p.aE, p.bE));
}

double tauPStar(ResponseTimeModel model, double c, double Re, const ResponseTimeParameters& p) {
    switch (model) {
        case ResponseTimeModel::RichardsonZaki: return tauPStarRichardsonZaki(c, Re, p.n);
        case ResponseTimeModel::Engelund: return tauPStarEngelund(c, Re, p.aE, p.bE);
        case ResponseTimeModel::LeeHuang: return tauPStarLeeHuang(c, Re, p);
        case ResponseTimeModel::LeeHuangPiecewise: return tauPStarPiecewise(c, Re, p);
    }
    throw std::logic_error("unhandled ResponseTimeModel");
}

double responseTime(ResponseTimeModel model, double c, double Re,
                    const ResponseTimeParameters& p, const Material& m) {
    return tauPStar(model, c, Re, p) * m.responseTimeScale();
}

}  // namespace gc::closures
