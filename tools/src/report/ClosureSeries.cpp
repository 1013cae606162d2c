#include "report/ClosureSeries.hpp"

#include "common/Errors.hpp"

#include <cmath>
#include <limits>

namespace gc {

namespace cl = closures;

namespace {

std::vector<std::string> responseTimeColumns() {
    std::vector<std::string> columns{"c", "Re_p"};
    for (const auto& name : cl::responseTimeModelNames()) columns.push_back("tau_p_star_" + name);
    return columns;
}

std::vector<double> responseTimeRow(double c, double Re, const cl::ResponseTimeParameters& p) {
    std::vector<double> row{c, Re};
    for (const auto& name : cl::responseTimeModelNames()) {
        row.push_back(cl::tauPStar(cl::parseResponseTimeModel(name), c, Re, p));
    }
    return row;
}

void requirePoints(int points) {
    if (points < 2) throw InputError("a range needs at least 2 points");
}

}  // namespace

std::vector<double> linearRange(double from, double to, int points) {
    requirePoints(points);
    std::vector<double> v(points);
    for (int i = 0; i < points; ++i) v[i] = from + (to - from) * i / (points - 1);
    return v;
}

std::vector<double> logRange(double from, double to, int points) {
    if (!(from > 0.0 && to > 0.0)) throw InputError("a logarithmic range needs positive bounds");
    std::vector<double> v = linearRange(std::log(from), std::log(to), points);
    for (double& x : v) x = std::exp(x);
    return v;
}

Table responseTimeOverConcentration(const std::vector<double>& c, double Re,
                                    const cl::ResponseTimeParameters& p) {
    Table t{responseTimeColumns(), {}};
    for (double ci : c) t.rows.push_back(responseTimeRow(ci, Re, p));
    return t;
}

Table responseTimeOverReynolds(double c, const std::vector<double>& Re,
                               const cl::ResponseTimeParameters& p) {
    Table t{responseTimeColumns(), {}};
    for (double r : Re) t.rows.push_back(responseTimeRow(c, r, p));
    return t;
}

Table criticalConcentrationOverReynolds(const std::vector<double>& Re,
                                        const cl::ResponseTimeParameters& p) {
    Table t{{"Re_p", "c_r_lower", "c_r_upper"}, {}};
    for (double r : Re) {
        const auto roots = cl::criticalConcentrations(r, p);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double upper = roots.empty() ? nan : roots.back();
        // The root next below c_r continues the lower branch of Fig. C.1.
        const double lower = roots.size() > 1 ? roots[roots.size() - 2] : nan;
        t.rows.push_back({r, lower, upper});
    }
    return t;
}

}  // namespace gc
