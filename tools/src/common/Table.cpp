#include "common/Table.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace gc {

void writeCsv(const Table& table, std::ostream& os) {
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        fmt::print(os, "{}{}", i ? "," : "", table.columns[i]);
    }
    fmt::print(os, "\n");
    for (const auto& row : table.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (std::isnan(row[i])) {
                fmt::print(os, "{}NaN", i ? "," : "");
            } else {
                fmt::print(os, "{}{:.10g}", i ? "," : "", row[i]);
            }
        }
        fmt::print(os, "\n");
    }
}

void writeCsvFile(const Table& table, const std::filesystem::path& path) {
    std::ostringstream text;
    writeCsv(table, text);
    writeFileAtomically(path, text.str());
}

std::string readTextFile(const std::filesystem::path& path) {
    std::ifstream is(path, std::ios::binary);
    std::ostringstream text;
    text << is.rdbuf();
    return text.str();
}

std::map<std::string, std::string> readKeyValueFile(const std::filesystem::path& path) {
    std::ifstream is(path);
    std::map<std::string, std::string> values;
    for (std::string line; std::getline(is, line);) {
        const auto eq = line.find('=');
        if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 1);
    }
    return values;
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
        os << text;
        os.flush();
        if (!os) throw Failure(fmt::format("cannot write {}", tmp.string()));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw Failure(fmt::format("cannot rename {} to {}: {}", tmp.string(), path.string(), ec.message()));
}

}  // namespace gc
