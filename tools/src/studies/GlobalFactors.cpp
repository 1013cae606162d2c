#include "studies/GlobalFactors.hpp"

#include "closures/ResponseTime.hpp"
#include "common/Errors.hpp"
#include "studies/Sensitivity.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace gc {

namespace {

// "K=1e5" -> {1e5}; "K=1e5..1e9 (1 of 3)" -> {1e5, 1e9}
std::vector<double> variantValues(const std::string& value) {
    const auto dots = value.find("..");
    if (dots == std::string::npos) return {std::stod(value)};
    return {std::stod(value.substr(0, dots)), std::stod(value.substr(dots + 2))};
}

Factor& factorNamed(std::vector<Factor>& factors, const std::string& name) {
    for (auto& f : factors) {
        if (f.name == name) return f;
    }
    return factors.emplace_back(Factor{name, NAN, NAN, false, {}});
}

}  // namespace

std::vector<Factor> tableFactors(const std::vector<PaperValue>& paper, const std::string& packing) {
    const std::string table = packingCase(packing).table;
    std::vector<Factor> factors;
    for (const auto& v : paper) {
        if (v.source != table || v.variant == "base") continue;
        const auto eq = v.variant.find('=');
        const std::string name = v.variant.substr(0, eq), value = v.variant.substr(eq + 1);
        Factor& f = factorNamed(factors, name);
        if (name == "tau_p") {
            f.categories = closures::responseTimeModelNames();
            continue;
        }
        for (const double x : variantValues(value)) {
            f.lo = std::isnan(f.lo) ? x : std::min(f.lo, x);
            f.hi = std::isnan(f.hi) ? x : std::max(f.hi, x);
        }
        f.logScale = f.lo > 0 && f.hi / f.lo >= 100;
    }
    return factors;
}

std::vector<Factor> keepFactors(const std::vector<Factor>& factors, const std::vector<std::string>& names) {
    if (names.empty()) return factors;
    std::vector<Factor> kept;
    std::vector<std::string> known;
    for (const auto& f : factors) known.push_back(f.name);
    for (const auto& name : names) {
        const auto it = std::find(known.begin(), known.end(), name);
        if (it == known.end()) {
            throw InputError(fmt::format("--parameters: '{}' is not varied in this table: allowed {}", name,
                                         fmt::join(known, ", ")));
        }
        kept.push_back(factors[it - known.begin()]);
    }
    return kept;
}

std::string factorValue(const Factor& f, double u) {
    if (!f.categories.empty()) {
        const auto n = f.categories.size();
        return f.categories[std::min(static_cast<std::size_t>(u * n), n - 1)];
    }
    const double x = f.logScale ? f.lo * std::pow(f.hi / f.lo, u) : f.lo + u * (f.hi - f.lo);
    return fmt::format("{:.6g}", x);
}

double paperRange(const std::vector<PaperValue>& paper, const std::string& packing, const std::string& name) {
    const std::string table = packingCase(packing).table;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : paper) {
        const bool row = v.variant == "base" || v.variant.rfind(name + "=", 0) == 0;
        if (v.source != table || v.quantity != "L" || !row) continue;
        lo = std::min(lo, v.value), hi = std::max(hi, v.value);
    }
    return hi >= lo ? hi - lo : NAN;  // NaN: no L in the table for it
}

std::vector<int> ranksOf(const std::vector<double>& values) {
    std::vector<int> ranks;
    for (const double v : values) {
        int above = 1;
        for (const double w : values) above += std::isfinite(w) && (!std::isfinite(v) || w > v);
        ranks.push_back(above);
    }
    return ranks;
}

double unitOf(const Factor& f, double x) {
    const double u = f.logScale ? std::log(x / f.lo) / std::log(f.hi / f.lo) : (x - f.lo) / (f.hi - f.lo);
    return std::clamp(u, 0.0, 1.0);
}

UnitPoint unitPointOf(const std::vector<Factor>& factors, const CaseSpec& spec) {
    UnitPoint u;
    for (const auto& f : factors) {
        if (!f.categories.empty()) {
            throw InputError(fmt::format("--parameters: '{}' is a choice among {}, not a number to fit", f.name,
                                         fmt::join(f.categories, ", ")));
        }
        const double x = f.name == "1/sigma_c" ? 1 / specValue(spec, "sigma_c") : specValue(spec, f.name);
        u.push_back(unitOf(f, x));
    }
    return u;
}

std::vector<std::string> factorOverrides(const std::vector<Factor>& factors, const UnitPoint& u) {
    std::vector<std::string> overrides;
    double eta1 = NAN, eta2 = NAN;
    for (std::size_t i = 0; i < factors.size(); ++i) {
        const Factor& f = factors[i];
        const std::string value = factorValue(f, u[i]);
        if (f.name == "tau_p") {
            overrides.push_back("tau_p.model=" + value);
        } else if (f.name == "1/sigma_c") {
            const double inverse = std::stod(value);
            overrides.push_back(fmt::format("sigma_c={:.6g}", sigmaCFromInverse(inverse)));
        } else if (f.name == "eta_2") {
            eta2 = std::stod(value);  // written last, against eta_1
        } else {
            if (f.name == "eta_1") eta1 = std::stod(value);
            overrides.push_back(f.name + "=" + value);
        }
    }
    if (!std::isnan(eta2)) overrides.push_back(fmt::format("eta_2={:.6g}", std::isnan(eta1) ? eta2 : std::max(eta1, eta2)));
    return overrides;
}

}  // namespace gc
