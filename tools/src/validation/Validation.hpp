// The checks of `collapse validate`: a run against the paper's reported
// values and the digitized experiments, each with an error measure that a
// named tolerance can bound.
#pragma once

#include "results/RunResults.hpp"
#include "validation/Experiments.hpp"
#include "validation/PaperValues.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gc {

struct Check {
    std::string name;         // e.g. "paper_L@0.66", "front_rms", "profile_rms@1.32"
    std::string description;
    double value;             // the run's number (m, or - for ratios)
    double reference;         // the paper's or the experiment's (NaN for norms)
    double error;             // relative error, RMS [m], distance [m] or speed [m/s]
    std::string errorKind;    // "relative", "rms [m]", "distance [m]", "speed [m/s]"
    bool length;              // value and reference in m (shown in cm), else plain numbers
    std::optional<double> tolerance;
    bool passed() const { return !tolerance || error <= *tolerance; }
};

// Every check that the run's time span allows, for `packing` ("loose" or "dense").
std::vector<Check> buildChecks(const RunResults& run, const std::vector<MeasuredSeries>& experiments,
                               const std::vector<PaperValue>& paper, const std::string& packing);

// Display of a check's numbers: lengths in cm, speeds in mm/s, relative
// errors in %, other values as numbers; "-" for NaN.
std::string formatValue(const Check& c, double v);
std::string formatError(const Check& c, double e);
std::string statusOf(const Check& c);  // "report" (no tolerance), "ok" or "FAIL"

// Attaches tolerances: a key names a check, or all checks "key@..."; a key
// that matches nothing is an InputError listing the check names.
void applyTolerances(std::vector<Check>& checks, const std::map<std::string, double>& tolerances);

}  // namespace gc
