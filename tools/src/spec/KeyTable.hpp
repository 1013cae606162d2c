// The table of a case spec's keys (internal to spec/): each numeric key's
// field, kind, range, meaning and place in the generated case, and the names
// of the keys that are not numbers. CaseSpec.cpp reads and checks a spec by
// it; specKeys() describes it.
#pragma once

#include "spec/CaseSpec.hpp"

#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace gc::keys {

enum class Kind { Real, Count, CountOrOff, Switch };  // Count: whole >= 1; CountOrOff: 0 too; Switch: 0 or 1

using Field = std::variant<double*, int*>;
using Range = std::function<std::optional<std::string>(const CaseSpec&, double)>;  // "allowed ..." if out

struct NumericKey {
    const char* name;  // "section.key"
    std::function<Field(CaseSpec&)> field;
    Range range;       // empty: checked by closures::validate (or by its kind)
    Kind kind;
    const char* meaning;
    const char* entry;  // "file: keyword" in the generated case, or ""
};

const std::vector<NumericKey>& numericKeys();
void setValue(const Field& f, double v);
double valueOf(const Field& f);

// Keys that are not numbers.
constexpr const char* kNameKey = "case.name";
constexpr const char* kModelKey = "tau_p.model";
constexpr const char* kProbesKey = "probes.bed";
constexpr const char* kTurbulenceKey = "turbulence.model";
constexpr const char* kDepositKey = "geometry.deposit";
const std::vector<std::string>& turbulenceModels();  // laminar, LaunderSharma
const std::vector<std::string>& deposits();          // column, pile

// Every key's name, "section.key".
std::vector<std::string> allKeys();

// "model.b" -> "b": the key as it may be given bare, and the closures' name of it.
std::string bareName(const std::string& key);

// The closures' checks of the material, model, regularisation and settled
// contacts: throws closures::ParameterError.
void validateClosures(const CaseSpec& s);

}  // namespace gc::keys
