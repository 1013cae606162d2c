#include "common/Table.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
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

namespace {

// Writes all of `text` to `fd` and flushes it to the disk; false (errno set) on any failure.
bool writeAndSync(int fd, const std::string& text) {
    for (std::size_t done = 0; done < text.size();) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file that cannot be synced (a device)
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
    // Written beside the target, synced, then renamed over it: a reader, a
    // crash or a full disk sees the old file or the new one, never a part.
    const std::filesystem::path tmp = temporaryFor(path);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    bool ok = fd >= 0 && writeAndSync(fd, text);
    int error = errno;
    if (fd >= 0 && ::close(fd) != 0 && ok) {
        ok = false;  // a full disk may only show at close
        error = errno;
    }
    if (!ok) abandonWrite(tmp, path, std::strerror(error));
    replaceWith(tmp, path);
}

std::filesystem::path temporaryFor(const std::filesystem::path& path) { return path.string() + ".tmp"; }

namespace {

// Fault injection for the tests (docs/faults.md): GC_FAULT_TERM_AT_WRITE=N
// sends this process SIGTERM at its N-th atomic write, with the new file
// complete under its temporary name and not yet moved over the old one:
// the worst instant for a signal to land.
void injectedTerm() {
    static const long at = [] {
        const char* n = std::getenv("GC_FAULT_TERM_AT_WRITE");
        return n ? std::strtol(n, nullptr, 10) : 0L;
    }();
    static long writes = 0;
    if (at > 0 && ++writes == at) std::raise(SIGTERM);
}

}  // namespace

void replaceWith(const std::filesystem::path& temporary, const std::filesystem::path& path) {
    injectedTerm();
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) abandonWrite(temporary, path, ec.message());
}

void abandonWrite(const std::filesystem::path& temporary, const std::filesystem::path& path,
                  const std::string& reason) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    throw Failure(fmt::format("cannot write {}: {}{}", path.string(), reason,
                              std::filesystem::exists(path) ? " (the previous file is kept)" : ""));
}

}  // namespace gc
