// The reference a user would run instead of this solver: the same tank,
// mesh and initial column for OpenFOAM's own twoPhaseEulerFoam, set up the
// usual way for dense granular flow (kinetic theory with Johnson-Jackson-
// Schaeffer friction, the Gidaspow-Ergun-Wen-Yu drag, laminar water), as
// in OpenFOAM's fluidisedBed tutorial. Used by `collapse bench` to compare
// cost on equal terms; its physics is not the paper's.
#pragma once

#include "spec/CaseSpec.hpp"

#include <map>
#include <string>

namespace gc {

// Relative path -> content of the twoPhaseEulerFoam case for `spec`
// (material, geometry, grid, end time, time-step limits).
std::map<std::string, std::string> twoPhaseEulerCaseFiles(const CaseSpec& spec);

}  // namespace gc
