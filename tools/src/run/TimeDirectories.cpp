#include "run/TimeDirectories.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <system_error>

namespace gc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDivider =
    "// ************************************************************************* //";

std::optional<double> timeValue(const fs::path& dir) {
    const std::string name = dir.filename().string();
    try {
        std::size_t used = 0;
        const double t = std::stod(name, &used);
        if (used == name.size()) return t;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

// The written times of one root (a case or a processor directory), by value.
std::map<double, fs::path> timesOf(const fs::path& root) {
    std::map<double, fs::path> times;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        if (!entry.is_directory()) continue;
        if (const auto t = timeValue(entry.path())) times.emplace(*t, entry.path());
    }
    return times;
}

// The last non-blank line of a file, read from its end.
std::string lastLine(const fs::path& file) {
    std::ifstream is(file, std::ios::binary);
    if (!is) return {};
    is.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(is.tellg());
    const std::streamoff tail = std::min<std::streamoff>(size, 256);
    std::string text(static_cast<std::size_t>(tail), '\0');
    is.seekg(size - tail);
    is.read(text.data(), tail);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) {
        text.pop_back();
    }
    const auto at = text.rfind('\n');
    return at == std::string::npos ? text : text.substr(at + 1);
}

std::vector<std::string> topLevelFiles(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        if (entry.is_regular_file()) names.push_back(entry.path().filename().string());
    }
    return names;
}

// What is wrong with a time directory, or nothing.
std::optional<std::string> problemOf(const fs::path& timeDir, const fs::path& reference) {
    for (const auto& name : topLevelFiles(reference)) {
        if (!fs::exists(timeDir / name)) return fmt::format("{} missing", (timeDir / name).string());
    }
    if (!fs::exists(timeDir / "uniform/time")) {
        return fmt::format("{} missing", (timeDir / "uniform/time").string());
    }
    std::error_code ec;
    for (const auto& entry : fs::recursive_directory_iterator(timeDir, ec)) {
        if (entry.is_regular_file() && lastLine(entry.path()) != kDivider) {
            return fmt::format("{} cut short", entry.path().string());
        }
    }
    return std::nullopt;
}

// The roots the solver resumes from: the processor directories of a
// decomposed case, else the case itself.
std::vector<fs::path> resumeRoots(const fs::path& caseDir) {
    std::vector<fs::path> roots;
    for (int i = 0; fs::is_directory(caseDir / fmt::format("processor{}", i)); ++i) {
        roots.push_back(caseDir / fmt::format("processor{}", i));
    }
    if (roots.empty()) roots.push_back(caseDir);
    return roots;
}

fs::path tornName(const fs::path& timeDir) {
    fs::path target = timeDir.string() + ".torn";
    for (int n = 2; fs::exists(target); ++n) target = fmt::format("{}.torn{}", timeDir.string(), n);
    return target;
}

// The problem of the latest time (not 0) in any root, or nothing; `latest`
// is set to that time.
std::optional<std::string> latestProblem(const std::vector<fs::path>& roots, double& latest) {
    latest = 0;
    for (const auto& root : roots) {
        const auto times = timesOf(root);
        if (!times.empty()) latest = std::max(latest, times.rbegin()->first);
    }
    if (latest <= 0) return std::nullopt;
    for (const auto& root : roots) {
        auto times = timesOf(root);
        const auto it = times.find(latest);
        if (it == times.end()) return fmt::format("{} has no time {}", root.string(), latest);
        const fs::path reference = it == times.begin() ? root / "0" : std::prev(it)->second;
        if (auto problem = problemOf(it->second, reference)) return problem;
    }
    return std::nullopt;
}

}  // namespace

std::vector<double> writtenTimes(const fs::path& root) {
    std::vector<double> times;
    for (const auto& [t, dir] : timesOf(root)) {
        if (t > 0) times.push_back(t);
    }
    return times;
}

std::optional<fs::path> timeDirectoryAt(const fs::path& root, double time) {
    const auto times = timesOf(root);
    const auto it = times.lower_bound(time - 1e-9);
    if (it == times.end() || it->first > time + 1e-9) return std::nullopt;
    return it->second;
}

bool hasWrittenTimes(const fs::path& root) { return !writtenTimes(root).empty(); }

namespace {

double latestWritten(const fs::path& root) {
    const auto times = writtenTimes(root);
    return times.empty() ? 0.0 : times.back();
}

constexpr double kSameTime = 1e-12;  // [s]

}  // namespace

bool newestInProcessors(const fs::path& caseDir) {
    return latestWritten(caseDir / "processor0") > latestWritten(caseDir) + kSameTime;
}

bool needsDecomposition(const fs::path& caseDir, int ranks) {
    return !fs::is_directory(caseDir / fmt::format("processor{}", ranks - 1)) ||
           fs::is_directory(caseDir / fmt::format("processor{}", ranks)) ||
           latestWritten(caseDir) > latestWritten(caseDir / "processor0") + kSameTime;
}

bool isCompleteTime(const fs::path& timeDir, const fs::path& reference) {
    return !problemOf(timeDir, reference);
}

std::vector<std::string> setAsideTornTimes(const fs::path& caseDir) {
    std::vector<std::string> lines;
    const auto roots = resumeRoots(caseDir);
    double latest = 0;
    while (const auto problem = latestProblem(roots, latest)) {
        for (const auto& root : roots) {
            const auto times = timesOf(root);
            const auto it = times.find(latest);
            if (it == times.end()) continue;
            const fs::path target = tornName(it->second);
            fs::rename(it->second, target);
            lines.push_back(fmt::format("time {} is incomplete ({}); set aside as {}",
                                        it->second.filename().string(), *problem, target.string()));
        }
    }
    return lines;
}

}  // namespace gc
