#include "spec/CaseSpec.hpp"
#include "spec/KeyTable.hpp"

#include "common/Errors.hpp"
#include "common/IniFile.hpp"
#include "common/Suggest.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

namespace gc {

namespace {

using namespace keys;

// The spec's keys are snake_case; those renamed to it are refused with
// their new name.
const std::map<std::string, std::string> kRenamedKeys{
    {"regularisation.DSmall", "regularisation.D_small"},
    {"regularisation.nuMax", "regularisation.nu_max"},
    {"regularisation.cGap", "regularisation.c_gap"},
    {"regularisation.cResidual", "regularisation.c_residual"},
    {"regularisation.packingCompression", "regularisation.packing_compression"},
    {"regularisation.packingCompressionCells", "regularisation.packing_compression_cells"},
};

void refuseRenamed(const std::string& where, const std::string& key) {
    for (const auto& [old, now] : kRenamedKeys) {
        if (key == old || key == bareName(old)) {
            throw InputError(fmt::format("{}: key '{}' is now '{}'", where, key, now));
        }
    }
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
            if (bareName(k) == key) matches.push_back(k);
        }
        if (matches.size() == 1) return matches.front();
    }
    refuseRenamed(where, key);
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
    if (k.kind == Kind::CountOrOff) {
        require(v == 0 || (v >= 1 && v == std::floor(v)), where, k.name, v, "0 (off) or a whole number >= 1");
    }
    if (k.kind == Kind::Switch) require(v == 0 || v == 1, where, k.name, v, "0 or 1");
    setValue(f, v);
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
        spec.turbulence.model = oneOf(where, full, value, turbulenceModels());
    } else if (full == kDepositKey) {
        spec.geometry.deposit = oneOf(where, full, value, deposits());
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
        validateClosures(s);
    } catch (const closures::ParameterError& e) {
        // Named as the spec names it: the closures' symbol is the key's bare name
        const std::string key = resolveKey(where, e.name());
        require(false, where, key, specValue(s, key), e.allowed());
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

closures::SettledContactParameters settledContactParameters(const CaseSpec& spec) {
    auto contacts = spec.settledContacts.coeffs;
    contacts.restBySpeed = spec.settledContacts.restSpeed == 1;
    contacts.stiffOnset = spec.settledContacts.stiffOnset == 1;
    return contacts;
}

bool isMultiple(double length, double cell) {
    const double n = length / cell;
    return std::abs(n - std::round(n)) < 1e-6 * n;
}

MeshLine CaseSpec::meshX() const {
    return meshLine(geometry.tankLength, grading.fineLength, cellSize, grading.coarseCellSize);
}
MeshLine CaseSpec::meshY() const {
    return meshLine(geometry.tankHeight, grading.fineHeight, cellSize, grading.coarseCellSize);
}
int CaseSpec::cellsX() const { return meshX().cells(); }
int CaseSpec::cellsY() const { return meshY().cells(); }
std::string CaseSpec::gridDescription() const {
    const MeshLine x = meshX(), y = meshY();
    std::vector<std::string> fine;
    if (x.fineEnd() > 0) fine.push_back(fmt::format("x < {:g} m", x.fineEnd()));
    if (y.fineEnd() > 0) fine.push_back(fmt::format("y < {:g} m", y.fineEnd()));
    std::string text = fmt::format("{} x {} cells of {:g} m", x.cells(), y.cells(), cellSize);
    if (fine.empty()) return text;
    return text + fmt::format(" over {}, growing to {:g} m beyond", fmt::join(fine, " and "), grading.coarseCellSize);
}
bool CaseSpec::shearDilation() const {
    return settledContacts.active == 1 && settledContacts.coeffs.dilationStrain > 0 && geometry.deposit == "column";
}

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
