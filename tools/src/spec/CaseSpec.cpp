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
#include <sstream>

namespace gc {

namespace {

struct NumericKey {
    const char* name;  // "section.key"
    std::function<double&(CaseSpec&)> field;
};

const std::vector<NumericKey>& numericKeys() {
    static const std::vector<NumericKey> keys = {
        {"material.rho_f", [](CaseSpec& s) -> double& { return s.material.rhoF; }},
        {"material.nu_f", [](CaseSpec& s) -> double& { return s.material.nuF; }},
        {"material.rho_s", [](CaseSpec& s) -> double& { return s.material.rhoS; }},
        {"material.d", [](CaseSpec& s) -> double& { return s.material.d; }},
        {"material.g", [](CaseSpec& s) -> double& { return s.material.g; }},
        {"model.a", [](CaseSpec& s) -> double& { return s.model.a; }},
        {"model.b", [](CaseSpec& s) -> double& { return s.model.b; }},
        {"model.I_o", [](CaseSpec& s) -> double& { return s.model.I0; }},
        {"model.eta_1", [](CaseSpec& s) -> double& { return s.model.eta1; }},
        {"model.eta_2", [](CaseSpec& s) -> double& { return s.model.eta2; }},
        {"model.c_o", [](CaseSpec& s) -> double& { return s.model.c0; }},
        {"model.c_c", [](CaseSpec& s) -> double& { return s.model.cc; }},
        {"model.c_rcp", [](CaseSpec& s) -> double& { return s.model.crcp; }},
        {"model.K", [](CaseSpec& s) -> double& { return s.model.K; }},
        {"model.chi", [](CaseSpec& s) -> double& { return s.model.chi; }},
        {"model.C_e3", [](CaseSpec& s) -> double& { return s.model.Ce3; }},
        {"model.sigma_c", [](CaseSpec& s) -> double& { return s.model.sigmaC; }},
        {"tau_p.n", [](CaseSpec& s) -> double& { return s.model.tauP.n; }},
        {"tau_p.a_E", [](CaseSpec& s) -> double& { return s.model.tauP.aE; }},
        {"tau_p.b_E", [](CaseSpec& s) -> double& { return s.model.tauP.bE; }},
        {"tau_p.c_m", [](CaseSpec& s) -> double& { return s.model.tauP.cm; }},
        {"geometry.tank_length", [](CaseSpec& s) -> double& { return s.geometry.tankLength; }},
        {"geometry.tank_height", [](CaseSpec& s) -> double& { return s.geometry.tankHeight; }},
        {"geometry.column_width", [](CaseSpec& s) -> double& { return s.geometry.columnWidth; }},
        {"geometry.column_height", [](CaseSpec& s) -> double& { return s.geometry.columnHeight; }},
        {"geometry.c_i", [](CaseSpec& s) -> double& { return s.geometry.ci; }},
        {"geometry.pile_slope", [](CaseSpec& s) -> double& { return s.geometry.pileSlope; }},
        {"mesh.cell_size", [](CaseSpec& s) -> double& { return s.cellSize; }},
        {"time.end", [](CaseSpec& s) -> double& { return s.time.end; }},
        {"time.write_interval", [](CaseSpec& s) -> double& { return s.time.writeInterval; }},
        {"time.diagnostics_interval", [](CaseSpec& s) -> double& { return s.time.diagnosticsInterval; }},
        {"time.max_co", [](CaseSpec& s) -> double& { return s.time.maxCo; }},
        {"time.max_co_dense", [](CaseSpec& s) -> double& { return s.time.maxCoDense; }},
        {"time.max_delta_c", [](CaseSpec& s) -> double& { return s.time.maxDeltaC; }},
        {"time.max_delta_t", [](CaseSpec& s) -> double& { return s.time.maxDeltaT; }},
        {"time.min_delta_t", [](CaseSpec& s) -> double& { return s.time.minDeltaT; }},
        {"time.outer_correctors", [](CaseSpec& s) -> double& { return s.time.outerCorrectors; }},
        {"time.mixture_predictor", [](CaseSpec& s) -> double& { return s.time.mixturePredictor; }},
        {"regularisation.DSmall", [](CaseSpec& s) -> double& { return s.regularisation.DSmall; }},
        {"regularisation.nuMax", [](CaseSpec& s) -> double& { return s.regularisation.nuMax; }},
        {"regularisation.cGap", [](CaseSpec& s) -> double& { return s.regularisation.cGap; }},
        {"regularisation.cResidual", [](CaseSpec& s) -> double& { return s.regularisation.cResidual; }},
        {"regularisation.packingCompression",
         [](CaseSpec& s) -> double& { return s.regularisation.packingCompression; }},
        {"regularisation.packingCompressionCells",
         [](CaseSpec& s) -> double& { return s.regularisation.packingCompressionCells; }},
        {"turbulence.tau_c", [](CaseSpec& s) -> double& { return s.turbulence.tauC; }},
        {"turbulence.k", [](CaseSpec& s) -> double& { return s.turbulence.k0; }},
        {"turbulence.epsilon", [](CaseSpec& s) -> double& { return s.turbulence.epsilon0; }},
    };
    return keys;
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

double parseDouble(const std::string& where, const std::string& key, const std::string& text) {
    if (const auto v = parseNumber(text)) return *v;
    throw InputError(fmt::format("{}: {} = '{}' is not a number", where, key, text));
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
            if (full == k.name) k.field(spec) = parseDouble(where, full, value);
        }
    }
}

void require(bool ok, const std::string& where, const std::string& key, double value,
             const std::string& allowed) {
    if (!ok) {
        throw InputError(
            fmt::format("{}: {} = {:g} is out of range: allowed {}", where, key, value, allowed));
    }
}

// A count given as a number: outer correctors, cells of reach
void requireCount(double value, const std::string& where, const std::string& key) {
    require(value >= 1 && value == std::floor(value), where, key, value, "a whole number >= 1");
}

void validate(const CaseSpec& s, const std::string& where) {
    try {
        closures::validate(s.material);
        closures::validate(s.model);
    } catch (const closures::ParameterError& e) {
        throw InputError(fmt::format("{}: {}", where, e.what()));
    }
    const auto& g = s.geometry;
    require(g.ci > 0 && g.ci < s.model.cc, where, "geometry.c_i", g.ci,
            fmt::format("0 < c_i < c_c ({:g})", s.model.cc));
    require(g.tankLength > 0, where, "geometry.tank_length", g.tankLength, "> 0");
    require(g.tankHeight > 0, where, "geometry.tank_height", g.tankHeight, "> 0");
    require(g.columnWidth > 0 && g.columnWidth < g.tankLength, where, "geometry.column_width",
            g.columnWidth, "0 < width < tank_length");
    require(g.columnHeight > 0 && g.columnHeight < g.tankHeight, where, "geometry.column_height",
            g.columnHeight, "0 < height < tank_height");
    require(g.deposit == "pile" ? g.pileSlope >= 0 : g.pileSlope == 0, where, "geometry.pile_slope",
            g.pileSlope, g.deposit == "pile" ? ">= 0" : "0 unless deposit = pile");
    require(s.cellSize > 0 && isMultiple(g.tankLength, s.cellSize) && isMultiple(g.tankHeight, s.cellSize),
            where, "mesh.cell_size", s.cellSize, "> 0, dividing tank_length and tank_height");
    const auto& t = s.time;
    require(t.end > 0, where, "time.end", t.end, "> 0");
    require(t.writeInterval > 0, where, "time.write_interval", t.writeInterval, "> 0");
    require(t.diagnosticsInterval > 0, where, "time.diagnostics_interval", t.diagnosticsInterval, "> 0");
    require(t.maxCo > 0 && t.maxCo <= 1, where, "time.max_co", t.maxCo, "0 < max_co <= 1");
    require(t.maxCoDense > 0 && t.maxCoDense <= 1, where, "time.max_co_dense", t.maxCoDense,
            "0 < max_co_dense <= 1");
    require(t.maxDeltaC > 0 && t.maxDeltaC <= 1, where, "time.max_delta_c", t.maxDeltaC,
            "0 < max_delta_c <= 1");
    require(t.maxDeltaT > t.minDeltaT && t.minDeltaT > 0, where, "time.max_delta_t", t.maxDeltaT,
            "> min_delta_t > 0");
    requireCount(t.outerCorrectors, where, "time.outer_correctors");
    require(t.mixturePredictor == 0 || t.mixturePredictor == 1, where, "time.mixture_predictor",
            t.mixturePredictor, "0 or 1");
    const auto& r = s.regularisation;
    require(r.DSmall > 0, where, "regularisation.DSmall", r.DSmall, "> 0");
    require(r.nuMax > 0, where, "regularisation.nuMax", r.nuMax, "> 0");
    require(r.cGap > 0 && r.cGap < s.model.cc, where, "regularisation.cGap", r.cGap, "0 < cGap < c_c");
    require(r.cResidual > 0 && r.cResidual < 1e-2, where, "regularisation.cResidual", r.cResidual,
            "0 < cResidual < 0.01");
    require(r.packingCompression >= 0, where, "regularisation.packingCompression",
            r.packingCompression, ">= 0");
    requireCount(r.packingCompressionCells, where, "regularisation.packingCompressionCells");
    const auto& tu = s.turbulence;
    require(tu.tauC > 0, where, "turbulence.tau_c", tu.tauC, "> 0");
    require(tu.k0 > 0, where, "turbulence.k", tu.k0, "> 0");
    require(tu.epsilon0 > 0, where, "turbulence.epsilon", tu.epsilon0, "> 0");
    for (double x : s.bedProbes) {
        require(x > 0 && x < g.tankLength, where, "probes.bed", x, "inside (0, tank_length)");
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

std::string canonicalText(const CaseSpec& spec) {
    CaseSpec copy = spec;
    std::string text = fmt::format("{} = {}\n{} = {}\n{} = {:.17g}\n{} = {}\n{} = {}\n", kNameKey,
                                   spec.name, kModelKey, closures::toString(spec.responseTimeModel),
                                   kProbesKey, fmt::join(spec.bedProbes, " "), kTurbulenceKey,
                                   spec.turbulence.model, kDepositKey, spec.geometry.deposit);
    for (const auto& k : numericKeys()) text += fmt::format("{} = {:.17g}\n", k.name, k.field(copy));
    return text;
}

}  // namespace gc
