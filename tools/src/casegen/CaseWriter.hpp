// Writes the OpenFOAM case directory of a spec: blockMesh, setFields, the
// granularTwoPhaseFoam dictionaries and initial fields. Deterministic: the
// same spec gives the same bytes. The directory records the resolved spec
// in case-spec.ini; generating into a directory made from another spec is
// refused, the same spec again is a no-op.
#pragma once

#include "spec/CaseSpec.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gc {

// The FoamFile header of a dictionary of the case.
std::string foamHeader(const CaseSpec& spec, const char* cls, const char* object);

// The tank as one 2-D block: patches bottom, leftWall, rightWall, top (walls)
// and frontAndBack (empty).
std::string blockMeshDict(const CaseSpec& spec);

// setFieldsDict of the initial column: the volScalarFieldValue entries
// `outside` everywhere, `inside` in the column box (both as setFields lists).
std::string columnSetFieldsDict(const CaseSpec& spec, const std::string& outside,
                                const std::string& inside);

// The cell centre in the top right corner of the tank, "(x y z)": where the
// pressure level is fixed.
std::string pressureReferencePoint(const CaseSpec& spec);

// constant/g of the spec's gravity.
std::string gravityField(const CaseSpec& spec);

// A uniform initial field; `patches` are boundaryField entries for the
// walls (frontAndBack is added, empty).
std::string foamField(const CaseSpec& spec, const char* cls, const char* name, const char* dims,
                      const char* value, const std::string& patches);

// c of the static pile (geometry.deposit = pile), cell by cell in blockMesh's
// order (x fastest): Eq. (13) inverted at the lithostatic load (rho_s -
// rho_f) g depth of the cell centre below h(x) = column_height - pile_slope x;
// 0 above the pile.
std::vector<double> pileConcentration(const CaseSpec& spec);

// The onset of each cell's contact law (0/cContactOnset) of a column under
// shear dilation (settled_contacts.dilation_strain > 0), in blockMesh's
// order: closures::preparedOnset of c_i at the submerged weight of the
// column above the cell centre, (rho_s - rho_f) g c_i (column_height - y);
// c_o outside the column, and throughout a column too loose to dilate
// (closures::dilatantPacking: the loose one contracts when sheared).
std::vector<double> preparedOnsets(const CaseSpec& spec);

// Where the grains count as shed by the column (the diagnostics' solid_beyond):
// half a centimetre past the initial face, since the dense column's dilatancy
// moves its face by 1-3 mm without anything leaving it.
double shedBoundary(const CaseSpec& spec);

// Its column in collapseDiagnostics.dat, e.g. "solid_beyond(x=0.065)".
std::string shedColumn(const CaseSpec& spec);

// Relative path -> content, for every file of the case.
std::map<std::string, std::string> caseFiles(const CaseSpec& spec);

// Writes every file of `files` (relative path -> content) under `dir`, each
// atomically.
void writeCaseFiles(const std::map<std::string, std::string>& files, const std::filesystem::path& dir);

enum class WriteOutcome { Written, Unchanged };

// Throws InputError when `dir` exists but holds another spec (naming the
// first key that differs) or is not a generated case.
WriteOutcome writeCase(const CaseSpec& spec, const std::filesystem::path& dir);

}  // namespace gc
