// What a finished run left behind, read back: the collapseDiagnostics time
// series and the contour profiles h(x) (postProcessing/collapse/<t0>/).
#pragma once

#include "common/Point.hpp"
#include "diagnostics/ContourMetrics.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gc {

struct RunResults {
    std::vector<std::string> columns;          // "Time", "H(c=0.5)", ...
    std::vector<std::vector<double>> rows;     // one per diagnostics write
    // level ("0.5", "0.1") -> time -> profile
    std::map<std::string, std::map<double, std::vector<diagnostics::ProfilePoint>>> profiles;
    // Where the grid's fine cells end (mesh.fine_length, fine_height; its
    // case-spec.ini), 0 along a side they cover whole
    double fineLength = 0;
    double fineHeight = 0;

    // (time, value) of a column; throws InputError naming the column when absent
    std::vector<Point> series(const std::string& column) const;
    // The profile of `level` written closest to `time`, if within `tolerance`
    const std::vector<diagnostics::ProfilePoint>* profileNear(const std::string& level, double time,
                                                              double tolerance) const;
    // How far the c = 0.1 contour reached past the fine cells over the run
    // [m]: 0 on a uniform grid or while the grains stayed on them
    double reachPastFineCells() const;
};

// Reads <runDir>/postProcessing/collapse/<t0>/ (every start time, in order,
// so that a resumed run reads as one). Throws InputError when nothing is there.
RunResults readRunResults(const std::filesystem::path& runDir);

}  // namespace gc
