#include "studies/Calibration.hpp"

#include <nlopt.h>

#include <cmath>
#include <stdexcept>

namespace gc {

double calibrationMisfit(const std::vector<Check>& checks) {
    double front = std::nan(""), profiles = 0;
    int n = 0;
    for (const auto& c : checks) {
        if (c.name == "front_rms") front = c.error;
        if (c.name.rfind("profile_rms@", 0) == 0 && std::isfinite(c.error)) profiles += c.error, ++n;
    }
    return n > 0 ? front + profiles / n : front;
}

namespace {

struct Objective {
    const std::function<double(const UnitPoint&)>& f;
    double penalty;
    std::vector<Evaluation> evaluations;
};

double callObjective(unsigned k, const double* x, double* /*gradient: none, derivative-free*/, void* data) {
    auto& o = *static_cast<Objective*>(data);
    UnitPoint u(x, x + k);
    const double value = o.f(u);
    const double misfit = std::isfinite(value) ? value : o.penalty;
    o.evaluations.push_back({std::move(u), misfit});
    return misfit;
}

}  // namespace

std::vector<Evaluation> minimise(const std::function<double(const UnitPoint&)>& f, const UnitPoint& start,
                                 int evaluations, double step, double penalty) {
    const auto k = static_cast<unsigned>(start.size());
    if (k == 0 || evaluations < 1) throw std::invalid_argument("minimise: needs a factor and an evaluation");
    nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, k);
    const std::vector<double> lower(k, 0.0), upper(k, 1.0), steps(k, step);
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_initial_step(opt, steps.data());
    nlopt_set_maxeval(opt, evaluations);
    nlopt_set_xtol_abs1(opt, 1e-3);
    Objective objective{f, penalty, {}};
    nlopt_set_min_objective(opt, callObjective, &objective);
    std::vector<double> x(start);
    double best = 0;
    const nlopt_result result = nlopt_optimize(opt, x.data(), &best);
    nlopt_destroy(opt);
    if (result < 0 && objective.evaluations.empty()) {
        throw std::runtime_error("minimise: NLopt failed before the first evaluation");
    }
    return objective.evaluations;
}

}  // namespace gc
