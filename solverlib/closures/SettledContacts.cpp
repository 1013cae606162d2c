#include "SettledContacts.hpp"

#include "Settling.hpp"
#include "SolidStress.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gc::closures {

void validate(const SettledContactParameters& s, const ModelParameters& p) {
    if (!(s.cSettled > 0.0 && s.cSettled < p.c0)) {
        throw ParameterError("c_settled", s.cSettled, fmt::format("in (0, c_o = {:g})", p.c0));
    }
    if (!(s.dilationStrain >= 0.0)) {
        throw ParameterError("dilation_strain", s.dilationStrain, ">= 0 (0: off)");
    }
    if (!(s.restShearFactor > 0.0)) {
        throw ParameterError("rest_shear_factor", s.restShearFactor, "> 0");
    }
    if (!(s.restLateralRatio > 0.0 && s.restLateralRatio <= 1.0)) {
        throw ParameterError("rest_lateral_ratio", s.restLateralRatio, "in (0, 1] (1: isotropic)");
    }
    if (s.restLateralRatio < 1.0 && !(s.dilationStrain > 0.0)) {
        throw ParameterError("rest_lateral_ratio", s.restLateralRatio,
                             "1 without a dilation strain (no prepared packing to carry it)");
    }
    if (!(s.peakFriction >= 0.0)) {
        throw ParameterError("peak_friction", s.peakFriction, ">= 0 (0: off)");
    }
    if (s.peakFriction > 0.0 && !(s.dilationStrain > 0.0)) {
        throw ParameterError("peak_friction", s.peakFriction,
                             "0 without a dilation strain (no prepared packing to carry it)");
    }
    if (!(s.peakStrain >= 0.0)) {
        throw ParameterError("peak_strain", s.peakStrain, ">= 0 (0: off)");
    }
    if (s.peakStrain > 0.0 && !(s.peakFriction > 0.0)) {
        throw ParameterError("peak_strain", s.peakStrain, "0 without a peak friction (no peak to lose)");
    }
}

double restShearRate(double ws, double n, double c, double d) {
    return hinderedVelocity(ws, c, n) / d;  // Eq. (19) over one grain
}

double restMotionRate(double D, double speed, double d, const SettledContactParameters& s) {
    return s.restBySpeed ? std::max(D, speed / d) : D;
}

double contactOnset(double previous, double c, double motion, double Drest,
                    const SettledContactParameters& s, const ModelParameters& p) {
    if (motion >= s.restShearFactor * Drest || c < s.cSettled) return p.c0;
    return std::min(previous, c);
}

double shearedLateralRatio(double previous, double strain, const SettledContactParameters& s) {
    return 1.0 - (1.0 - previous) * std::exp(-strain / s.dilationStrain);
}

double faceLateralShare(double gravityAlignment, double kO, double cpO, double kN, double cpN) {
    const double load = cpO + cpN;
    const double K = load > 0.0 ? (kO * cpO + kN * cpN) / load : 1.0;
    return 1.0 - (1.0 - K) * (1.0 - gravityAlignment);
}

double peakFriction(double onset, double share, const SettledContactParameters& s,
                    const ModelParameters& p) {
    return s.peakFriction * std::max(onset - p.c0, 0.0) * share;
}

double shearedPeakShare(double previous, double strain, const SettledContactParameters& s) {
    if (!(s.peakStrain > 0.0)) return previous;
    return previous * std::exp(-strain / s.peakStrain);
}

double preparedOnset(double c, double load, const SettledContactParameters& s, const ModelParameters& p) {
    if (s.stiffOnset) return elasticConcentration(elasticPressure(c, p) - load, p);
    return c - (elasticConcentration(load, p) - p.c0);  // Eq. (13) carries the load at c
}

bool dilatantPacking(double c, double bedLoad, const ModelParameters& p) {
    return elasticPressure(c, p) > bedLoad;
}

double shearedOnset(double previous, double c, double strain,
                    const SettledContactParameters& s, const ModelParameters& p) {
    const double kept = std::min(previous, std::max(c, p.c0)) - p.c0;
    return p.c0 + kept * std::exp(-strain / s.dilationStrain);
}

namespace {

bool incrementLaw(double onset, const SettledContactParameters& s, const ModelParameters& p) {
    return s.stiffOnset && onset > p.c0;
}

}  // namespace

// c* = c_o leaves c unchanged to the last bit: c + 0.
double settledElasticPressure(double c, double onset, const SettledContactParameters& s,
                              const ModelParameters& p) {
    if (incrementLaw(onset, s, p)) {
        return c > onset ? elasticPressure(c, p) - elasticPressure(onset, p) : 0.0;  // Eq. (13)'s increment
    }
    return elasticPressure(c + (p.c0 - onset), p);  // Eq. (13), shifted
}

double settledElasticPressureDerivative(double c, double onset, const SettledContactParameters& s,
                                        const ModelParameters& p) {
    if (incrementLaw(onset, s, p)) return c > onset ? elasticPressureDerivative(c, p) : 0.0;
    return elasticPressureDerivative(c + (p.c0 - onset), p);
}

}  // namespace gc::closures
