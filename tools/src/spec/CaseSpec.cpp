#include "spec/CaseSpec.hpp"

#include "common/Errors.hpp"
#include "common/IniFile.hpp"
#include "common/Suggest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <variant>

namespace gc {

namespace {

// Every numeric key in one table: its name, the field it sets, its kind and
// its allowed range. The ranges of the material and model keys are the
// closures' own (closures::validate, shared with the solver); a range that
// involves other keys is checked once all keys are read.
enum class Kind { Real, Count, Switch };  // Count: whole >= 1; Switch: 0 or 1

using Field = std::variant<double*, int*>;
using Range = std::function<std::optional<std::string>(const CaseSpec&, double)>;  // "allowed ..." if out

struct NumericKey {
    const char* name;  // "section.key"
    std::function<Field(CaseSpec&)> field;
    Range range;       // empty: checked by closures::validate
    Kind kind = Kind::Real;
};

Range when(std::function<bool(const CaseSpec&, double)> ok, std::string allowed) {
    return [ok = std::move(ok), allowed = std::move(allowed)](const CaseSpec& s, double v) {
        return ok(s, v) ? std::nullopt : std::optional<std::string>(allowed);
    };
}
Range positive() { return when([](const CaseSpec&, double v) { return v > 0; }, "> 0"); }
Range fraction(const std::string& name) {
    return when([](const CaseSpec&, double v) { return v > 0 && v <= 1; }, "0 < " + name + " <= 1");
}

#define GC_FIELD(member) [](CaseSpec& s) -> Field { return &s.member; }

const std::vector<NumericKey>& numericKeys() {
    static const std::vector<NumericKey> keys = {
        {"material.rho_f", GC_FIELD(material.rhoF), {}},
        {"material.nu_f", GC_FIELD(material.nuF), {}},
        {"material.rho_s", GC_FIELD(material.rhoS), {}},
        {"material.d", GC_FIELD(material.d), {}},
        {"material.g", GC_FIELD(material.g), {}},
        {"model.a", GC_FIELD(model.a), {}},
        {"model.b", GC_FIELD(model.b), {}},
        {"model.I_o", GC_FIELD(model.I0), {}},
        {"model.eta_1", GC_FIELD(model.eta1), {}},
        {"model.eta_2", GC_FIELD(model.eta2), {}},
        {"model.c_o", GC_FIELD(model.c0), {}},
        {"model.c_c", GC_FIELD(model.cc), {}},
        {"model.c_rcp", GC_FIELD(model.crcp), {}},
        {"model.K", GC_FIELD(model.K), {}},
        {"model.chi", GC_FIELD(model.chi), {}},
        {"model.C_e3", GC_FIELD(model.Ce3), {}},
        {"model.sigma_c", GC_FIELD(model.sigmaC), {}},
        {"tau_p.n", GC_FIELD(model.tauP.n), {}},
        {"tau_p.a_E", GC_FIELD(model.tauP.aE), {}},
        {"tau_p.b_E", GC_FIELD(model.tauP.bE), {}},
        {"tau_p.c_m", GC_FIELD(model.tauP.cm), {}},
        {"geometry.tank_length", GC_FIELD(geometry.tankLength), positive()},
        {"geometry.tank_height", GC_FIELD(geometry.tankHeight), positive()},
        {"geometry.column_width", GC_FIELD(geometry.columnWidth),
         when([](const CaseSpec& s, double v) { return v > 0 && v < s.geometry.tankLength; },
              "0 < width < tank_length")},
        {"geometry.column_height", GC_FIELD(geometry.columnHeight),
         when([](const CaseSpec& s, double v) { return v > 0 && v < s.geometry.tankHeight; },
              "0 < height < tank_height")},
        {"geometry.c_i", GC_FIELD(geometry.ci),
         [](const CaseSpec& s, double v) -> std::optional<std::string> {
             if (v > 0 && v < s.model.cc) return std::nullopt;
             return fmt::format("0 < c_i < c_c ({:g})", s.model.cc);
         }},
        {"geometry.pile_slope", GC_FIELD(geometry.pileSlope),
         [](const CaseSpec& s, double v) -> std::optional<std::string> {
             if (s.geometry.deposit == "pile") return v >= 0 ? std::nullopt : std::optional<std::string>(">= 0");
             return v == 0 ? std::nullopt : std::optional<std::string>("0 unless deposit = pile");
         }},
        {"mesh.cell_size", GC_FIELD(cellSize),
         when([](const CaseSpec& s, double v) {
                  return v > 0 && isMultiple(s.geometry.tankLength, v) && isMultiple(s.geometry.tankHeight, v);
              },
              "> 0, dividing tank_length and tank_height")},
        {"time.end", GC_FIELD(time.end), positive()},
        {"time.write_interval", GC_FIELD(time.writeInterval), positive()},
        {"time.diagnostics_interval", GC_FIELD(time.diagnosticsInterval), positive()},
        {"time.max_co", GC_FIELD(time.maxCo), fraction("max_co")},
        {"time.max_co_dense", GC_FIELD(time.maxCoDense), fraction("max_co_dense")},
        {"time.max_delta_c", GC_FIELD(time.maxDeltaC), fraction("max_delta_c")},
        {"time.max_delta_t", GC_FIELD(time.maxDeltaT),
         when([](const CaseSpec& s, double v) { return v > s.time.minDeltaT && s.time.minDeltaT > 0; },
              "> min_delta_t > 0")},
        {"time.min_delta_t", GC_FIELD(time.minDeltaT), positive()},
        {"time.outer_correctors", GC_FIELD(time.outerCorrectors), {}, Kind::Count},
        {"time.mixture_predictor", GC_FIELD(time.mixturePredictor), {}, Kind::Switch},
        {"regularisation.DSmall", GC_FIELD(regularisation.DSmall), positive()},
        {"regularisation.nuMax", GC_FIELD(regularisation.nuMax), positive()},
        {"regularisation.cGap", GC_FIELD(regularisation.cGap),
         when([](const CaseSpec& s, double v) { return v > 0 && v < s.model.cc; }, "0 < cGap < c_c")},
        {"regularisation.cResidual", GC_FIELD(regularisation.cResidual),
         when([](const CaseSpec&, double v) { return v > 0 && v < 1e-2; }, "0 < cResidual < 0.01")},
        {"regularisation.packingCompression", GC_FIELD(regularisation.packingCompression),
         when([](const CaseSpec&, double v) { return v >= 0; }, ">= 0")},
        {"regularisation.packingCompressionCells", GC_FIELD(regularisation.packingCompressionCells), {},
         Kind::Count},
        {"settled_contacts.active", GC_FIELD(settledContacts.active), {}, Kind::Switch},
        {"settled_contacts.c_settled", GC_FIELD(settledContacts.coeffs.cSettled), {}},
        {"turbulence.tau_c", GC_FIELD(turbulence.tauC), positive()},
        {"turbulence.k", GC_FIELD(turbulence.k0), positive()},
        {"turbulence.epsilon", GC_FIELD(turbulence.epsilon0), positive()},
    };
    return keys;
}

#undef GC_FIELD

double valueOf(const Field& f) {
    return std::visit([](auto* p) { return static_cast<double>(*p); }, f);
}

// Keys that are not numbers.
constexpr const char* kNameKey = "case.name";
constexpr const char* kModelKey = "tau_p.model";
constexpr const char* kProbesKey = "probes.bed";
constexpr const char* kTurbulenceKey = "turbulence.model";
const std::vector<std::string> kTurbulenceModels{"laminar", "LaunderSharma"};
constexpr const char* kDepositKey = "geometry.deposit";
const std::vector<std::string> kDeposits{"column", "pile"};

std::vector<std::string> allKeys() {
    std::vector<std::string> keys{kNameKey, kModelKey, kProbesKey, kTurbulenceKey, kDepositKey};
    for (const auto& k : numericKeys()) keys.emplace_back(k.name);
    return keys;
}

// OpenFOAM reads no scalar beyond 1e300 (doubleScalarVGREAT): a case with
// one would be written and then fail to load.
constexpr double kLargestScalar = 1e300;

double parseDouble(const std::string& where, const std::string& key, const std::string& text) {
    const auto v = parseNumber(text);
    if (!v) throw InputError(fmt::format("{}: {} = '{}' is not a number", where, key, text));
    if (std::abs(*v) > kLargestScalar) {
        throw InputError(fmt::format("{}: {} = '{}': allowed |value| <= {:g}, the largest scalar OpenFOAM reads",
                                     where, key, text, kLargestScalar));
    }
    return *v;
}

std::vector<double> parseList(const std::string& where, const std::string& key,
                              const std::string& text) {
    std::istringstream words(text);
    std::vector<double> values;
    for (std::string w; words >> w;) values.push_back(parseDouble(where, key, w));
    return values;
}

// "b" -> "model.b" when exactly one section has it; "section.key" as given.
std::string resolveKey(const std::string& where, const std::string& key) {
    const auto keys = allKeys();
    if (key.find('.') != std::string::npos) {
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) return key;
    } else {
        std::vector<std::string> matches;
        for (const auto& k : keys) {
            if (k.substr(k.find('.') + 1) == key) matches.push_back(k);
        }
        if (matches.size() == 1) return matches.front();
    }
    std::string message = fmt::format("{}: unknown key '{}'", where, key);
    if (auto guess = closestMatch(key, keys)) message += fmt::format(" (did you mean '{}'?)", *guess);
    throw InputError(message + fmt::format("; valid keys: {}", fmt::join(keys, ", ")));
}

const std::string& oneOf(const std::string& where, const std::string& key, const std::string& value,
                         const std::vector<std::string>& allowed) {
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
        throw InputError(
            fmt::format("{}: {} = '{}': allowed {}", where, key, value, fmt::join(allowed, ", ")));
    }
    return value;
}

// A case name becomes a file name (<name>.foam): letters, digits, - _ . only.
const std::string& caseName(const std::string& where, const std::string& value) {
    const bool allowed = !value.empty() && value.front() != '.' &&
                         std::all_of(value.begin(), value.end(), [](unsigned char ch) {
                             return std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.';
                         });
    if (!allowed) {
        throw InputError(fmt::format("{}: {} = '{}': allowed a name of letters, digits, '-', '_' and "
                                     "'.', not starting with '.'", where, kNameKey, value));
    }
    return value;
}

void require(bool ok, const std::string& where, const std::string& key, double value,
             const std::string& allowed) {
    if (!ok) {
        throw InputError(
            fmt::format("{}: {} = {:g} is out of range: allowed {}", where, key, value, allowed));
    }
}

// Counts and switches are whole numbers: checked as they are read.
void setNumber(const NumericKey& k, const Field& f, const std::string& where, double v) {
    if (k.kind == Kind::Count) require(v >= 1 && v == std::floor(v), where, k.name, v, "a whole number >= 1");
    if (k.kind == Kind::Switch) require(v == 0 || v == 1, where, k.name, v, "0 or 1");
    if (const auto* real = std::get_if<double*>(&f)) {
        **real = v;
    } else {
        *std::get<int*>(f) = static_cast<int>(v);
    }
}

void assign(CaseSpec& spec, const std::string& where, const std::string& key,
            const std::string& value) {
    const std::string full = resolveKey(where, key);
    if (full == kNameKey) {
        spec.name = caseName(where, value);
    } else if (full == kModelKey) {
        try {
            spec.responseTimeModel = closures::parseResponseTimeModel(value);
        } catch (const std::invalid_argument& e) {
            throw InputError(fmt::format("{}: {}: {}", where, full, e.what()));
        }
    } else if (full == kTurbulenceKey) {
        spec.turbulence.model = oneOf(where, full, value, kTurbulenceModels);
    } else if (full == kDepositKey) {
        spec.geometry.deposit = oneOf(where, full, value, kDeposits);
    } else if (full == kProbesKey) {
        spec.bedProbes = parseList(where, full, value);
    } else {
        for (const auto& k : numericKeys()) {
            if (full == k.name) setNumber(k, k.field(spec), where, parseDouble(where, full, value));
        }
    }
}

void validate(const CaseSpec& s, const std::string& where) {
    try {
        closures::validate(s.material);
        closures::validate(s.model);
        closures::validate(s.settledContacts.coeffs, s.model);
    } catch (const closures::ParameterError& e) {
        throw InputError(fmt::format("{}: {}", where, e.what()));
    }
    CaseSpec copy = s;
    for (const auto& k : numericKeys()) {
        if (!k.range) continue;
        const double v = valueOf(k.field(copy));
        if (const auto allowed = k.range(s, v)) require(false, where, k.name, v, *allowed);
    }
    for (double x : s.bedProbes) {
        require(x > 0 && x < s.geometry.tankLength, where, "probes.bed", x, "inside (0, tank_length)");
    }
}

}  // namespace

bool isMultiple(double length, double cell) {
    const double n = length / cell;
    return std::abs(n - std::round(n)) < 1e-6 * n;
}

int CaseSpec::cellsX() const { return static_cast<int>(std::lround(geometry.tankLength / cellSize)); }
int CaseSpec::cellsY() const { return static_cast<int>(std::lround(geometry.tankHeight / cellSize)); }

CaseSpec readCaseSpec(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    const IniFile ini = IniFile::read(path);
    CaseSpec spec;
    for (const auto& section : ini.sections()) {
        for (const auto& [key, value] : section.values) {
            assign(spec, path.string(), section.name + "." + key, value);
        }
    }
    for (const auto& o : overrides) {
        const auto eq = o.find('=');
        if (eq == std::string::npos) {
            throw InputError(fmt::format("--set {}: expected key=value", o));
        }
        assign(spec, "--set", o.substr(0, eq), o.substr(eq + 1));
    }
    validate(spec, path.string());
    return spec;
}

double specValue(const CaseSpec& spec, const std::string& key) {
    const std::string name = resolveKey("specValue", key);
    CaseSpec copy = spec;
    for (const auto& k : numericKeys()) {
        if (k.name == name) return valueOf(k.field(copy));
    }
    throw InputError(fmt::format("{} is not a numeric key of a case spec", name));
}

std::string canonicalText(const CaseSpec& spec) {
    CaseSpec copy = spec;
    std::string text = fmt::format("{} = {}\n{} = {}\n{} = {:.17g}\n{} = {}\n{} = {}\n", kNameKey,
                                   spec.name, kModelKey, closures::toString(spec.responseTimeModel),
                                   kProbesKey, fmt::join(spec.bedProbes, " "), kTurbulenceKey,
                                   spec.turbulence.model, kDepositKey, spec.geometry.deposit);
    for (const auto& k : numericKeys()) text += fmt::format("{} = {:.17g}\n", k.name, valueOf(k.field(copy)));
    return text;
}

}  // namespace gc
