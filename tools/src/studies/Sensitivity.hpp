// Sensitivity plans from the paper's Tables 3 and 4: one run per parameter
// value the paper varied, compared with the paper's H and L.
#pragma once

#include "validation/PaperValues.hpp"

#include <string>
#include <vector>

namespace gc {

struct Variant {
    std::string name;                    // as in the paper's table: "b=3", "tau_p=rz"
    std::string parameter;               // "b", "tau_p"
    std::vector<std::string> overrides;  // for readCaseSpec: "b=3", "tau_p.model=rz"
};

// The variants of Table 3 (loose) or Table 4 (dense). Rows that cannot be
// run as printed are left out and explained in `skipped`.
std::vector<Variant> sensitivityPlan(const std::vector<PaperValue>& paper, const std::string& packing,
                                     std::vector<std::string>& skipped);

// The variants of `plan` whose parameter is one of `parameters` (all when
// empty). Throws InputError naming an unknown parameter and the allowed ones.
std::vector<Variant> keepParameters(const std::vector<Variant>& plan,
                                    const std::vector<std::string>& parameters);

// sigma_c for the paper's 1/sigma_c: 1/sigma_c = 0 is no turbulent
// dispersion and diffusion, sigma_c -> inf (1e30).
double sigmaCFromInverse(double inverse);

// A directory name for a variant ("b=3" -> "b_3").
std::string variantSlug(const std::string& name);

}  // namespace gc
