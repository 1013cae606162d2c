// The digitized experiments of Rondon et al. (2011), read from a directory
// the user gives, as the project's manifest (reference-data/rondon2011.ini)
// describes them; every value converted to SI units.
#pragma once

#include "common/Point.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct MeasuredSeries {
    enum class Kind { Front, Profile };
    std::string name;      // manifest section, e.g. "loose.profile.0.66"
    Kind kind;
    std::string packing;   // "loose" or "dense"
    double time = 0.0;     // profiles: the time of the snapshot [s]
    bool suspect = false;  // flagged in the manifest (see its note)
    std::string note;
    // Front: (t [s], x_f [m]); profile: (x [m], h [m]).
    std::vector<Point> points;
};

// Reads every series of the manifest from `dataDir`. Throws InputError naming
// the directory, file, line or manifest key at fault.
std::vector<MeasuredSeries> loadExperiments(const std::filesystem::path& dataDir,
                                            const std::filesystem::path& manifest);

// The measured free-surface profiles of one packing ("loose" or "dense"), in manifest order.
std::vector<MeasuredSeries> profilesOf(const std::vector<MeasuredSeries>& measured, const std::string& packing);

// Two-column numeric text with a one-line header, tab, comma or space separated.
std::vector<Point> readTwoColumnFile(const std::filesystem::path& path);

}  // namespace gc
