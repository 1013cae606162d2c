// `collapse extract`: one finished run into one HDF5 file (docs/hdf5-schema.md).
#pragma once

#include <filesystem>

namespace gc {

// Writes `out` (atomically) from <caseDir>'s diagnostics, profiles, resolved
// spec, run state and logs. Throws InputError when the run has no output.
void extractRun(const std::filesystem::path& caseDir, const std::filesystem::path& out);

}  // namespace gc
