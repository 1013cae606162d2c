#include "Parameters.hpp"

#include <fmt/format.h>

namespace gc::closures {

ParameterError::ParameterError(const std::string& name, double value,
                               const std::string& allowed)
    : std::invalid_argument(
          fmt::format("parameter '{}' = {:g} is out of range: allowed {}", name, value, allowed)),
      name_(name),
      allowed_(allowed) {}

namespace {

void requirePositive(const char* name, double v) {
    if (!(v > 0.0)) throw ParameterError(name, v, "> 0");
}

void requireNonNegative(const char* name, double v) {
    if (!(v >= 0.0)) throw ParameterError(name, v, ">= 0");
}

// lo < v < hi, with the bounds named in the message.
void requireBetween(const char* name, double v, double lo, const std::string& loName,
                    double hi, const std::string& hiName) {
    if (!(v > lo && v < hi)) {
        throw ParameterError(name, v, fmt::format("{} < {} < {}", loName, name, hiName));
    }
}

std::string named(const char* name, double v) { return fmt::format("{} ({:g})", name, v); }

}  // namespace

void validate(const Material& m) {
    requirePositive("rho_f", m.rhoF);
    requirePositive("nu_f", m.nuF);
    requirePositive("d", m.d);
    requirePositive("g", m.g);
    // Grains heavier than the fluid: every settling closure assumes it.
    if (!(m.rhoS > m.rhoF)) {
        throw ParameterError("rho_s", m.rhoS, fmt::format("> rho_f ({:g})", m.rhoF));
    }
}

void validate(const ModelParameters& p) {
    requireNonNegative("a", p.a);
    requirePositive("b", p.b);
    requireNonNegative("I_o", p.I0);
    requirePositive("eta_1", p.eta1);
    if (!(p.eta2 >= p.eta1)) throw ParameterError("eta_2", p.eta2, ">= " + named("eta_1", p.eta1));
    requireBetween("c_o", p.c0, 0.0, "0", p.cc, named("c_c", p.cc));
    requireBetween("c_c", p.cc, p.c0, named("c_o", p.c0), p.crcp, named("c_rcp", p.crcp));
    requireBetween("c_rcp", p.crcp, p.cc, named("c_c", p.cc), 1.0, "1");
    requireNonNegative("K", p.K);
    requirePositive("chi", p.chi);
    requireNonNegative("C_e3", p.Ce3);
    requirePositive("sigma_c", p.sigmaC);
    validate(p.tauP);
}

void validate(const ResponseTimeParameters& p) {
    requirePositive("n", p.n);
    requirePositive("a_E", p.aE);
    requireNonNegative("b_E", p.bE);
    requireBetween("c_m", p.cm, 0.0, "0", 1.0, "1");
}

}  // namespace gc::closures
