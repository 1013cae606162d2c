#include "validation/PaperValues.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace gc {

namespace {

// Comma-separated fields, double quotes around fields holding commas.
std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (char ch : line) {
        if (ch == '"') {
            quoted = !quoted;
        } else if (ch == ',' && !quoted) {
            fields.emplace_back();
        } else {
            fields.back() += ch;
        }
    }
    return fields;
}

double number(const std::string& text) {
    return text.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(text);
}

}  // namespace

PackingCase packingCase(const std::string& packing) {
    if (packing == "loose") return {"case2-loose.ini", "table3", 0.66};
    if (packing == "dense") return {"case3-dense.ini", "table4", 9.0};
    throw InputError(fmt::format("--packing '{}': valid packings are loose, dense", packing));
}

std::vector<PaperValue> loadPaperValues(const std::filesystem::path& csv) {
    std::ifstream is(csv);
    if (!is) throw InputError(fmt::format("cannot read {}", csv.string()));
    std::vector<PaperValue> values;
    bool header = true;
    int lineNumber = 0;
    for (std::string line; std::getline(is, line);) {
        ++lineNumber;
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        const auto f = splitCsv(line);
        if (f.size() < 7) throw InputError(fmt::format("{}:{}: expected 8 fields", csv.string(), lineNumber));
        try {
            values.push_back({f[0], f[1], number(f[2]), f[3], f[4], number(f[5]), f[6],
                              f.size() > 7 ? f[7] : ""});
        } catch (const std::exception&) {
            throw InputError(fmt::format("{}:{}: not a number in '{}'", csv.string(), lineNumber, line));
        }
    }
    return values;
}

const PaperValue* paperBaseEntry(const std::vector<PaperValue>& values, const std::string& packing,
                                 const std::string& quantity, double time) {
    for (const auto& v : values) {
        if (v.packing == packing && v.variant == "base" && v.quantity == quantity &&
            std::abs(v.time - time) < 1e-9) {
            return &v;
        }
    }
    return nullptr;
}

double siValue(const PaperValue& v) { return v.unit == "cm" ? v.value * 0.01 : v.value; }

std::optional<double> paperBaseValue(const std::vector<PaperValue>& values,
                                     const std::string& packing, const std::string& quantity,
                                     double time) {
    const PaperValue* v = paperBaseEntry(values, packing, quantity, time);
    if (!v) return std::nullopt;
    return siValue(*v);
}

}  // namespace gc
