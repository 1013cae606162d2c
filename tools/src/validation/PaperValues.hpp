// The values Lee & Huang report (reference-data/lee-huang-paper.csv).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gc {

struct PaperValue {
    std::string source;    // table3, table4, sect4.2, ...
    std::string packing;   // loose, dense
    double time;           // s (NaN when not a time)
    std::string variant;   // base, b=3, tau_p=rz, ...
    std::string quantity;  // H, L, L_c0.1, c_max, ...
    double value;          // in `unit`
    std::string unit;
    std::string note;
};

// The paper's case of a packing and the time its Tables 3 and 4 report.
struct PackingCase {
    std::string spec;   // file in the cases folder
    std::string table;  // "table3" or "table4", the PaperValue source
    double time;        // [s]
};

// Throws InputError naming --packing and the valid packings.
PackingCase packingCase(const std::string& packing);

std::vector<PaperValue> loadPaperValues(const std::filesystem::path& csv);

// The base-case row of `quantity` for a packing at a time, if the paper has one.
const PaperValue* paperBaseEntry(const std::vector<PaperValue>& values, const std::string& packing,
                                 const std::string& quantity, double time);

// A row's value in SI units (cm converted to m).
double siValue(const PaperValue& v);

// The base-case value of `quantity` for a packing at a time, in SI units.
std::optional<double> paperBaseValue(const std::vector<PaperValue>& values,
                                     const std::string& packing, const std::string& quantity,
                                     double time);

}  // namespace gc
