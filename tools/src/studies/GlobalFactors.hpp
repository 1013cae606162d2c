// The uncertain parameters of a global sensitivity study and their ranges:
// by default each parameter the paper's Table 3 (loose) or Table 4 (dense)
// varies, over the span of the values it tried (K on a log scale, tau_p
// over the four models). A point of the unit hypercube becomes the
// overrides of one case spec.
#pragma once

#include "spec/CaseSpec.hpp"
#include "studies/MorrisScreening.hpp"
#include "validation/PaperValues.hpp"

#include <string>
#include <vector>

namespace gc {

struct Factor {
    std::string name;  // the paper's: "b", "K", "1/sigma_c", "tau_p"
    double lo = 0, hi = 1;
    bool logScale = false;                // lo (hi/lo)^u: K spans four decades
    std::vector<std::string> categories;  // tau_p: the models, equally likely
};

// The factors of the table for `packing`, in the table's order.
std::vector<Factor> tableFactors(const std::vector<PaperValue>& paper, const std::string& packing);

// The factors named (all when empty); throws InputError naming an unknown
// one and the allowed names.
std::vector<Factor> keepFactors(const std::vector<Factor>& factors, const std::vector<std::string>& names);

// The value of factor f at u in [0, 1], as text for a spec override.
std::string factorValue(const Factor& f, double u);

// The spread of L (c = 0.5) over the base run and the rows of the table
// that vary factor `name` (the paper's one-at-a-time measure) [cm]; NaN
// where the table gives no L for it.
double paperRange(const std::vector<PaperValue>& paper, const std::string& packing, const std::string& name);

// The rank of each value, 1 for the largest (NaN last).
std::vector<int> ranksOf(const std::vector<double>& values);

// Where the value x of factor f lies in [0, 1] (clamped); f not categorical.
double unitOf(const Factor& f, double x);

// The factors' values in `spec` as a point of [0, 1]^k (1/sigma_c from
// sigma_c); throws InputError for a categorical factor.
UnitPoint unitPointOf(const std::vector<Factor>& factors, const CaseSpec& spec);

// The overrides for readCaseSpec at point u: "b=2.5", "sigma_c=2" for
// 1/sigma_c = 0.5 (1e30 for 0), "tau_p.model=rz". Where eta_2 would fall
// below eta_1 it is raised to eta_1 (Eq. (14) needs eta_2 >= eta_1).
std::vector<std::string> factorOverrides(const std::vector<Factor>& factors, const UnitPoint& u);

}  // namespace gc
