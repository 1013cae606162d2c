// INI files ("[section]" then "key = value"; '#' starts a comment), read with
// Boost.Program_options' config parser: the format of the reference-data
// manifest and of the case specs.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gc {

// The whole of `text` as a number, or nothing (no partial reads: "2s" is not 2).
std::optional<double> parseNumber(const std::string& text);

class IniFile {
public:
    struct Section {
        std::string name;
        std::map<std::string, std::string> values;
    };

    // Throws InputError naming the file when it is missing or malformed.
    static IniFile read(const std::filesystem::path& path);

    const std::filesystem::path& path() const { return path_; }
    const std::vector<Section>& sections() const { return sections_; }

    // Throws InputError "<file>: [<section>] needs '<key>'" when absent.
    const std::string& require(const Section& s, const std::string& key) const;
    // As require(), and the value must be a number (InputError otherwise).
    double requireNumber(const Section& s, const std::string& key) const;
    static std::optional<std::string> find(const Section& s, const std::string& key);

private:
    std::filesystem::path path_;
    std::vector<Section> sections_;
};

}  // namespace gc
