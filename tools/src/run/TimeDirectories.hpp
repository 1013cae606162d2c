// The written time directories of a case, checked before a run resumes from
// the latest of them. A solver killed while it writes a time leaves a field
// file cut short, or missing; OpenFOAM would resume from that time and stop
// reading it ("Bad token"). Such a time is set aside (renamed to
// <time>.torn, which OpenFOAM does not take for a time) and the run resumes
// from the one before.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gc {

// True when every file under `timeDir` ends with OpenFOAM's closing divider
// and it holds every field file that `reference` (the time before it, or 0)
// holds at its top level, and its uniform/time.
bool isCompleteTime(const std::filesystem::path& timeDir, const std::filesystem::path& reference);

// The written times of `root` (a case or a processor directory) besides 0,
// ascending; none for a folder that does not exist.
std::vector<double> writtenTimes(const std::filesystem::path& root);

// The time directory of `root` at `time` (to 1e-9 s), if it has one.
std::optional<std::filesystem::path> timeDirectoryAt(const std::filesystem::path& root, double time);

// Whether `root` holds a written time besides 0: a multi-rank run that
// ended before its first write has none to reconstruct.
bool hasWrittenTimes(const std::filesystem::path& root);

// Whether the latest written time of a case lies only in its processor
// directories: a multi-rank run stopped before its times were gathered.
bool newestInProcessors(const std::filesystem::path& caseDir);

// Whether a run on `ranks` MPI ranks must decompose the case first: it has
// no processor directories for that many ranks, or more, or the case
// directory holds a later time than they do (a serial run went on after a
// multi-rank one), which the solver would not resume from.
bool needsDecomposition(const std::filesystem::path& caseDir, int ranks);

// Sets aside, from the latest down, every written time (not 0) of the case
// that is incomplete in the case directory or in any processor directory:
// renamed in each of them to <time>.torn (or .torn2, ...), never deleted.
// Returns one line per time set aside, naming what was wrong.
std::vector<std::string> setAsideTornTimes(const std::filesystem::path& caseDir);

}  // namespace gc
