#include "validation/Experiments.hpp"

#include "common/Errors.hpp"
#include "common/IniFile.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

namespace {

double lengthScale(const IniFile& ini, const IniFile::Section& s) {
    const std::string& unit = ini.require(s, "length_unit");
    if (unit == "m") return 1.0;
    if (unit == "cm") return 0.01;
    if (unit == "mm") return 0.001;
    throw InputError(fmt::format("{}: [{}] length_unit = '{}': valid units are m, cm, mm",
                                 ini.path().string(), s.name, unit));
}

MeasuredSeries readSeries(const fs::path& dataDir, const IniFile& ini, const IniFile::Section& s) {
    MeasuredSeries m;
    m.name = s.name;
    m.packing = ini.require(s, "packing");
    m.note = IniFile::find(s, "note").value_or("");
    m.suspect = IniFile::find(s, "suspect").value_or("no") == "yes";
    const std::string& kind = ini.require(s, "kind");
    const double length = lengthScale(ini, s);
    m.points = readTwoColumnFile(dataDir / ini.require(s, "file"));
    if (kind == "front") {
        m.kind = MeasuredSeries::Kind::Front;
        for (auto& p : m.points) p.y *= length;  // time stays in seconds
    } else if (kind == "profile") {
        m.kind = MeasuredSeries::Kind::Profile;
        m.time = ini.requireNumber(s, "time");
        for (auto& p : m.points) p = {p.x * length, p.y * length};
    } else {
        throw InputError(fmt::format("{}: [{}] kind = '{}': valid kinds are front, profile",
                                     ini.path().string(), s.name, kind));
    }
    return m;
}

}  // namespace

std::vector<Point> readTwoColumnFile(const fs::path& path) {
    std::ifstream is(path);
    if (!is) throw InputError(fmt::format("cannot read {}", path.string()));
    std::vector<Point> points;
    std::string line;
    std::getline(is, line);  // header
    for (int number = 2; std::getline(is, line); ++number) {
        for (char& ch : line) {
            if (ch == ',' || ch == '\t' || ch == ';' || ch == '\r') ch = ' ';
        }
        std::istringstream fields(line);
        Point p{};
        std::string extra;
        if (line.find_first_not_of(' ') == std::string::npos) continue;
        if (!(fields >> p.x >> p.y) || (fields >> extra)) {
            throw InputError(
                fmt::format("{}:{}: expected two numbers, got '{}'", path.string(), number, line));
        }
        points.push_back(p);
    }
    if (points.empty()) throw InputError(fmt::format("{}: no data rows", path.string()));
    return points;
}

std::vector<MeasuredSeries> loadExperiments(const fs::path& dataDir, const fs::path& manifest) {
    if (!fs::is_directory(dataDir)) {
        throw InputError(fmt::format(
            "experiment directory '{}' does not exist: give the folder holding the digitized "
            "Rondon et al. (2011) files (README, 'Reference data', says where to get them)",
            dataDir.string()));
    }
    const IniFile ini = IniFile::read(manifest);
    std::vector<MeasuredSeries> series;
    for (const auto& section : ini.sections()) series.push_back(readSeries(dataDir, ini, section));
    return series;
}

std::vector<MeasuredSeries> profilesOf(const std::vector<MeasuredSeries>& measured, const std::string& packing) {
    std::vector<MeasuredSeries> profiles;
    for (const auto& m : measured) {
        if (m.kind == MeasuredSeries::Kind::Profile && m.packing == packing) profiles.push_back(m);
    }
    return profiles;
}

}  // namespace gc
