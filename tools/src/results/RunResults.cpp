#include "results/RunResults.hpp"

#include "common/Errors.hpp"
#include "spec/CaseSpec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t#");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> fields;
    std::istringstream is(line);
    for (std::string f; std::getline(is, f, '\t');) {
        if (!trim(f).empty()) fields.push_back(trim(f));
    }
    return fields;
}

std::vector<double> numbers(const std::string& line) {
    std::istringstream is(line);
    std::vector<double> v;
    for (double x; is >> x;) v.push_back(x);
    return v;
}

void readDiagnostics(const fs::path& file, RunResults& r) {
    std::ifstream is(file);
    for (std::string line; std::getline(is, line);) {
        if (line.rfind("# Time", 0) == 0) {
            r.columns = splitTabs(line);
        } else if (!line.empty() && line[0] != '#') {
            auto row = numbers(line);
            if (row.size() != r.columns.size()) {
                throw InputError(fmt::format("{}: a row has {} values for {} columns",
                                             file.string(), row.size(), r.columns.size()));
            }
            // A resumed run repeats the rows after its restart time: keep the latest.
            while (!r.rows.empty() && r.rows.back()[0] >= row[0]) r.rows.pop_back();
            r.rows.push_back(std::move(row));
        }
    }
}

void readProfiles(const fs::path& file, const std::string& level, RunResults& r) {
    std::ifstream is(file);
    std::map<double, std::vector<diagnostics::ProfilePoint>> fromFile;
    for (std::string line; std::getline(is, line);) {
        if (line.empty() || line[0] == '#') continue;
        const auto v = numbers(line);
        if (v.size() != 3) throw InputError(fmt::format("{}: expected 'time x h' rows", file.string()));
        fromFile[v[0]].push_back({v[1], v[2]});
    }
    // A resumed run writes again the times after its restart: the later file wins.
    for (auto& [t, profile] : fromFile) r.profiles[level][t] = std::move(profile);
}

}  // namespace

std::vector<Point> RunResults::series(const std::string& column) const {
    const auto it = std::find(columns.begin(), columns.end(), column);
    if (it == columns.end()) {
        throw InputError(fmt::format("the run's diagnostics have no column '{}'", column));
    }
    const auto index = static_cast<std::size_t>(it - columns.begin());
    std::vector<Point> s;
    for (const auto& row : rows) s.push_back({row[0], row[index]});
    return s;
}

const std::vector<diagnostics::ProfilePoint>* RunResults::profileNear(const std::string& level,
                                                                       double time,
                                                                       double tolerance) const {
    const auto it = profiles.find(level);
    if (it == profiles.end()) return nullptr;
    const std::vector<diagnostics::ProfilePoint>* best = nullptr;
    double bestGap = tolerance;
    for (const auto& [t, profile] : it->second) {
        if (std::abs(t - time) <= bestGap) {
            bestGap = std::abs(t - time);
            best = &profile;
        }
    }
    return best;
}

double RunResults::reachPastFineCells() const {
    double past = 0;
    const auto reach = [&](const char* column, double end) {
        if (end <= 0) return;
        for (const auto& p : series(column)) past = std::max(past, p.y - end);
    };
    reach("L(c=0.1)", fineLength);
    reach("H(c=0.1)", fineHeight);
    return past;
}

RunResults readRunResults(const fs::path& runDir) {
    const fs::path base = runDir / "postProcessing" / "collapse";
    std::vector<fs::path> starts;
    if (fs::is_directory(base)) {
        for (const auto& e : fs::directory_iterator(base)) starts.push_back(e.path());
    }
    std::sort(starts.begin(), starts.end(), [](const fs::path& a, const fs::path& b) {
        return std::stod(a.filename().string()) < std::stod(b.filename().string());
    });
    RunResults r;
    for (const auto& dir : starts) {
        // An attempt restarted from the same time as an earlier one finds the
        // earlier file there, and OpenFOAM names its own after the start
        // time: read it second, so that its rows replace the earlier ones.
        for (const auto& name : {std::string("collapseDiagnostics.dat"),
                                 "collapseDiagnostics_" + dir.filename().string() + ".dat"}) {
            if (fs::exists(dir / name)) readDiagnostics(dir / name, r);
        }
        for (const char* level : {"0.5", "0.1"}) {
            const fs::path p = dir / (std::string("profile_c") + level + ".dat");
            if (fs::exists(p)) readProfiles(p, level, r);
        }
    }
    if (r.rows.empty()) {
        throw InputError(fmt::format(
            "{}: no collapseDiagnostics output under postProcessing/collapse (has the run started?)",
            runDir.string()));
    }
    if (fs::exists(runDir / "case-spec.ini")) {
        const CaseSpec spec = readCaseSpec(runDir / "case-spec.ini", {});
        r.fineLength = spec.meshX().fineEnd();
        r.fineHeight = spec.meshY().fineEnd();
    }
    return r;
}

}  // namespace gc
