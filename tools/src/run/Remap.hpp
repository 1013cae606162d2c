// A case that starts from another run's fields at one of its written times,
// on the grid and with the settings of its own spec: the source's fields
// mapped onto its mesh by OpenFOAM's mapFieldsPar (-consistent: the same
// tank, any cell size that divides it; cell volume weights, so the grains'
// volume is kept). For the questions a restart answers: is what
// moves after time T the grid's (the same state on finer and coarser grids),
// or what does a setting change from T on.
#pragma once

#include "spec/CaseSpec.hpp"

#include <filesystem>
#include <string>

namespace gc {

// The name of the written time directory of `source` at `time` (to 1e-9
// s). Throws InputError naming the times it has, or when the directory
// holds no fields there (a multi-rank run not reconstructed at that time).
std::string sourceTimeName(const std::filesystem::path& source, double time);

// Writes the case of `spec` into `out` (as collapse generate does), makes its
// mesh and maps the fields of `source` at `time` into its time directory of
// that name, from which `collapse run` runs it on. The utilities' output
// goes to out/log.remap. Throws InputError when the spec's tank is not the
// run's or `out` already holds written times, Failure (with the log's
// tail) when a utility fails. Returns the time directory's name.
std::string remapCase(const CaseSpec& spec, const std::filesystem::path& source, double time,
                      const std::filesystem::path& out);

}  // namespace gc
