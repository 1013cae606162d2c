#include "common/IniFile.hpp"

#include "common/Errors.hpp"

#include <boost/program_options.hpp>
#include <fmt/format.h>

#include <fstream>

namespace gc {

namespace po = boost::program_options;

std::optional<double> parseNumber(const std::string& text) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size()) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

IniFile IniFile::read(const std::filesystem::path& path) {
    std::ifstream is(path);
    if (!is) throw InputError(fmt::format("cannot read {}", path.string()));
    po::parsed_options parsed(nullptr);
    try {
        parsed = po::parse_config_file(is, po::options_description(), true);
    } catch (const po::error& e) {
        throw InputError(fmt::format("{}: {}", path.string(), e.what()));
    }
    IniFile file;
    file.path_ = path;
    for (const auto& option : parsed.options) {
        const auto dot = option.string_key.rfind('.');
        if (dot == std::string::npos) {
            throw InputError(fmt::format("{}: '{}' is outside any [section]", path.string(),
                                         option.string_key));
        }
        const std::string section = option.string_key.substr(0, dot);
        if (file.sections_.empty() || file.sections_.back().name != section) {
            file.sections_.push_back({section, {}});
        }
        file.sections_.back().values[option.string_key.substr(dot + 1)] =
            option.value.empty() ? std::string() : option.value.front();
    }
    return file;
}

const std::string& IniFile::require(const Section& s, const std::string& key) const {
    const auto it = s.values.find(key);
    if (it == s.values.end()) {
        throw InputError(fmt::format("{}: [{}] needs '{}'", path_.string(), s.name, key));
    }
    return it->second;
}

double IniFile::requireNumber(const Section& s, const std::string& key) const {
    const std::string& text = require(s, key);
    if (const auto v = parseNumber(text)) return *v;
    throw InputError(fmt::format("{}: [{}] {} = '{}' is not a number", path_.string(), s.name,
                                 key, text));
}

std::optional<std::string> IniFile::find(const Section& s, const std::string& key) {
    const auto it = s.values.find(key);
    if (it == s.values.end()) return std::nullopt;
    return it->second;
}

}  // namespace gc
