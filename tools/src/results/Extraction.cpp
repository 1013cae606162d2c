#include "results/Extraction.hpp"

#include "common/Errors.hpp"
#include "common/IniFile.hpp"
#include "common/Table.hpp"
#include "results/Hdf5File.hpp"
#include "results/RunResults.hpp"
#include "run/RunState.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

// The rest of the line after the first `key`, up to a space or newline.
std::string valueAfter(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos) return "unknown";
    const auto begin = at + key.size();
    return text.substr(begin, text.find_first_of(" \n", begin) - begin);
}

// Every "key = value" of the resolved spec as an attribute of /parameters,
// numbers as numbers.
void writeParameters(Hdf5File& h5, const fs::path& caseDir) {
    std::istringstream spec(readTextFile(caseDir / "case-spec.ini"));
    for (std::string line; std::getline(spec, line);) {
        const auto eq = line.find(" = ");
        if (eq == std::string::npos) continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
        if (const auto number = parseNumber(value)) {
            h5.writeAttribute("/parameters", key, *number);
        } else {
            h5.writeAttribute("/parameters", key, value);
        }
    }
}

void writeRunInfo(Hdf5File& h5, const fs::path& caseDir) {
    const std::string log = readTextFile(caseDir / "log.solver");
    double steps = 0;
    for (auto at = log.find("\nTime = "); at != std::string::npos; at = log.find("\nTime = ", at + 1)) {
        ++steps;
    }
    const RunState state = readRunState(caseDir);
    h5.writeAttribute("/", "solver", "granularTwoPhaseFoam");
    h5.writeAttribute("/", "openfoam_build", valueAfter(log, "Build  : "));
    h5.writeAttribute("/", "git_revision", GC_GIT_REVISION);
    h5.writeAttribute("/", "run_status", toString(state.status));
    h5.writeAttribute("/", "wall_seconds", state.wallSeconds);
    h5.writeAttribute("/", "time_steps", steps);
    const std::string cells = valueAfter(readTextFile(caseDir / "constant/polyMesh/owner"), "nCells:");
    h5.writeAttribute("/", "cells", cells == "unknown" ? 0.0 : std::stod(cells));
}

// The SI unit of a collapseDiagnostics column, by its name ("1": a fraction).
std::string unitOf(const std::string& column) {
    const auto starts = [&](const char* prefix) { return column.rfind(prefix, 0) == 0; };
    if (column == "time") return "s";
    if (starts("H(") || starts("L(")) return "m";
    if (starts("pd_")) return "Pa";
    if (column == "solid_mass") return "kg/m";
    return "1";  // c_max, solid_beyond(x=...)
}

void writeDiagnostics(Hdf5File& h5, const RunResults& r) {
    for (std::size_t i = 0; i < r.columns.size(); ++i) {
        std::vector<double> column;
        for (const auto& row : r.rows) column.push_back(row[i]);
        const std::string name = i == 0 ? std::string("time") : r.columns[i];
        h5.writeVector("/diagnostics/" + name, column);
        h5.writeAttribute("/diagnostics/" + name, "units", unitOf(name));
    }
}

void writeProfiles(Hdf5File& h5, const RunResults& r) {
    for (const auto& [level, byTime] : r.profiles) {
        if (byTime.empty()) continue;
        const std::string group = "/profiles/c" + level;
        std::vector<double> times, x;
        std::vector<std::vector<double>> h;
        for (const auto& p : byTime.begin()->second) x.push_back(p.x);
        for (const auto& [t, profile] : byTime) {
            if (profile.size() != x.size()) continue;  // a partial write at a kill
            times.push_back(t);
            std::vector<double> row;
            for (const auto& p : profile) row.push_back(p.h);
            h.push_back(std::move(row));
        }
        h5.writeVector(group + "/time", times);
        h5.writeVector(group + "/x", x);
        h5.writeMatrix(group + "/h", h);
        h5.writeAttribute(group + "/time", "units", "s");
        for (const char* metres : {"/x", "/h"}) h5.writeAttribute(group + metres, "units", "m");
    }
}

}  // namespace

void extractRun(const fs::path& caseDir, const fs::path& out) {
    const RunResults results = readRunResults(caseDir);
    const fs::path tmp = temporaryFor(out);
    try {
        Hdf5File h5(tmp, Hdf5File::Mode::Create);
        writeRunInfo(h5, caseDir);
        writeParameters(h5, caseDir);
        writeDiagnostics(h5, results);
        writeProfiles(h5, results);
    } catch (const std::exception& e) {
        abandonWrite(tmp, out, e.what());  // the previous results.h5, if any, stays whole
    }
    replaceWith(tmp, out);
}

}  // namespace gc
