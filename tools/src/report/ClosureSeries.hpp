// Closure values over ranges, as tables: the data behind `collapse closures
// table` and the figures of `collapse closures plot` (paper Figs. 1, C.1).
#pragma once

#include "closures/ResponseTime.hpp"
#include "common/Table.hpp"

#include <vector>

namespace gc {

std::vector<double> linearRange(double from, double to, int points);
std::vector<double> logRange(double from, double to, int points);

// Columns c, Re_p, then tau_p* of every model (rz, engelund, new, c1).
Table responseTimeOverConcentration(const std::vector<double>& c, double Re,
                                    const closures::ResponseTimeParameters& p);
Table responseTimeOverReynolds(double c, const std::vector<double>& Re,
                               const closures::ResponseTimeParameters& p);

// Columns Re_p, c_r_lower, c_r_upper (Eq. (28)): c_r_upper is c_r, c_r_lower
// the root next below it, NaN where Eq. (28) has a single root.
Table criticalConcentrationOverReynolds(const std::vector<double>& Re,
                                        const closures::ResponseTimeParameters& p);

}  // namespace gc
