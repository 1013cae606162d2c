#include "FrontRest.hpp"

#include <algorithm>
#include <cstddef>

namespace gc::diagnostics {

bool FrontRest::add(double t, const std::vector<double>& fronts) {
    if (!(criterion_.window > 0.0)) return false;  // off: keep no history
    samples_.emplace_back(t, fronts);
    // Keep the newest sample at or before the window's start, so that the
    // samples kept span the window
    const double start = t - criterion_.window;
    while (samples_.size() > 1 && samples_[1].first <= start) samples_.pop_front();
    if (samples_.front().first > start) return false;
    for (std::size_t i = 0; i < fronts.size(); ++i) {
        const auto [low, high] = std::minmax_element(
            samples_.begin(), samples_.end(),
            [i](const auto& a, const auto& b) { return a.second[i] < b.second[i]; });
        if (high->second[i] - low->second[i] >= criterion_.distance) return false;
    }
    return true;
}

}  // namespace gc::diagnostics
