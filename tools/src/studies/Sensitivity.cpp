#include "studies/Sensitivity.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>

namespace gc {

std::vector<Variant> sensitivityPlan(const std::vector<PaperValue>& paper, const std::string& packing,
                                     std::vector<std::string>& skipped) {
    const std::string table = packingCase(packing).table;
    std::vector<Variant> plan;
    std::set<std::string> seen;
    for (const auto& v : paper) {
        if (v.source != table || v.variant == "base" || !seen.insert(v.variant).second) continue;
        const auto eq = v.variant.find('=');
        const std::string parameter = v.variant.substr(0, eq), value = v.variant.substr(eq + 1);
        if (value.find("..") != std::string::npos) {
            skipped.push_back(v.variant + ": the paper gives three values without the parameter values");
        } else if (parameter == "1/sigma_c") {
            const double sigmaC = sigmaCFromInverse(std::stod(value));
            plan.push_back({v.variant, parameter, {fmt::format("sigma_c={:.17g}", sigmaC)}});
        } else if (parameter == "tau_p") {
            plan.push_back({v.variant, parameter, {"tau_p.model=" + value}});
        } else {
            plan.push_back({v.variant, parameter, {v.variant}});
        }
    }
    return plan;
}

std::vector<Variant> keepParameters(const std::vector<Variant>& plan,
                                    const std::vector<std::string>& parameters) {
    if (parameters.empty()) return plan;
    std::vector<std::string> known;
    for (const auto& v : plan) {
        if (std::find(known.begin(), known.end(), v.parameter) == known.end()) known.push_back(v.parameter);
    }
    for (const auto& p : parameters) {
        if (std::find(known.begin(), known.end(), p) == known.end()) {
            throw InputError(fmt::format("--parameters: '{}' is not varied in this table: allowed {}", p,
                                         fmt::join(known, ", ")));
        }
    }
    std::vector<Variant> kept;
    for (const auto& v : plan) {
        if (std::find(parameters.begin(), parameters.end(), v.parameter) != parameters.end()) kept.push_back(v);
    }
    return kept;
}

double sigmaCFromInverse(double inverse) { return inverse > 0 ? 1 / inverse : 1e30; }

std::string variantSlug(const std::string& name) {
    std::string slug = name;
    std::replace_if(slug.begin(), slug.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)) && ch != '.'; }, '_');
    return slug;
}

}  // namespace gc
