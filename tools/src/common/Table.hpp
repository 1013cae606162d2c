// A numeric table with named columns, written as CSV (NaN marks a value
// that does not exist, which gnuplot skips).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace gc {

struct Table {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

void writeCsv(const Table& table, std::ostream& os);

// Writes through a temporary file and a rename, so a reader never sees half a file.
void writeCsvFile(const Table& table, const std::filesystem::path& path);

// Writes `text` to `path` atomically: a temporary file in the same folder,
// synced to the disk, then renamed over `path`. A failed write (full disk,
// missing folder, no permission) throws Failure naming `path` and the
// reason, removes the temporary file and leaves the previous `path` as it was.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// The pieces of every atomic write (text, HDF5, figures, videos): the file is
// filled under temporaryFor(path), then moved over `path` by replaceWith;
// a write that failed is dropped by abandonWrite. Both throw Failure ("cannot
// write <path>: <reason>", and whether the previous file is kept), having
// removed the temporary file.
std::filesystem::path temporaryFor(const std::filesystem::path& path);
void replaceWith(const std::filesystem::path& temporary, const std::filesystem::path& path);
[[noreturn]] void abandonWrite(const std::filesystem::path& temporary, const std::filesystem::path& path,
                               const std::string& reason);

// The whole file as text; empty when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);

// The "key=value" lines of a file (run-state, slurm-result); empty when it
// cannot be read.
std::map<std::string, std::string> readKeyValueFile(const std::filesystem::path& path);

}  // namespace gc
