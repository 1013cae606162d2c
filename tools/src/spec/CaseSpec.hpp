// A case spec: everything that defines one run of the collapse (Table 2
// material, Table 1 model, tau_p model, tank and column, grid, time
// control, regularisation, probes), read from an INI file with overrides,
// validated before anything is written.
#pragma once

#include "closures/Parameters.hpp"
#include "closures/Regularisation.hpp"
#include "closures/ResponseTime.hpp"
#include "closures/SettledContacts.hpp"
#include "closures/Turbulence.hpp"
#include "spec/MeshLine.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gc {

struct CaseSpec {
    std::string name = "case";
    closures::Material material;
    closures::ModelParameters model;
    closures::ResponseTimeModel responseTimeModel = closures::ResponseTimeModel::LeeHuangPiecewise;
    struct Geometry {
        double tankLength = 0.30;
        double tankHeight = 0.10;
        double columnWidth = 0.06;
        double columnHeight = 0.048;
        double ci = 0.553;
        // "column": the column of Table 2 (column_width x column_height at
        // c_i). "pile": instead, a deposit at rest of height column_height at
        // the left wall and slope pile_slope (0: a flat bed), each cell at
        // the c where Eq. (13) carries the weight above it (the static-
        // balance benchmark).
        std::string deposit = "column";
        double pileSlope = 0;
    } geometry;
    double cellSize = 0.002;
    // Cells of cellSize over x < fineLength and y < fineHeight, growing
    // beyond them to coarseCellSize (spec/MeshLine.hpp); 0: the whole tank
    struct MeshGrading {
        double fineLength = 0;
        double fineHeight = 0;
        double coarseCellSize = 0;
    } grading;
    struct Time {
        double end = 1.32;
        double writeInterval = 0.22;
        double diagnosticsInterval = 0.01;
        double maxCo = 0.1;
        double maxCoDense = 0.1;
        double maxDeltaC = 5e-4;  // largest change of c in a step where grains touch
        double maxDeltaT = 1e-3;
        double minDeltaT = 1e-8;
        int outerCorrectors = 3;
        // Pore-pressure solves of each outer iteration (pEqn.H); the answer
        // depends on them (docs/numerics.md, "Pressure correctors")
        int pressureCorrectors = 1;
        // Absolute tolerance of the pore-pressure solves (normalised
        // residual; those before a step's last stop earlier at 1 % of their
        // initial residual); the replicates of a refinement study tighten
        // it to measure the run-to-run scatter
        double pressureTolerance = 1e-8;
        // Outer iterations of a step after one in which the dense packing
        // changed by less than quietDeltaC (packingPimpleControl.H); 0: off,
        // every step takes outerCorrectors
        int quietOuterCorrectors = 1;
        double quietDeltaC = 5e-5;
        int mixturePredictor = 1;  // 1: mixture predictor + SIMPLEC, 0: neither
        // The mixture predictor's residual: 0 the cells' (reconstructed face
        // forces), 1 the face system's, of which it takes predictorRelaxation
        // (mixturePredictor.H; docs/numerics.md, "The predictor's residual")
        int predictorFaceResidual = 0;
        double predictorRelaxation = 0.5;
        int fluxMemory = 0;        // the old face flux's share: 0 relative (v1912's), 1 courant
        // The run ends before `end` once no front (L of c = 0.5, 0.1) has
        // moved by restDistance [m] over the last restWindow [s]; 0: at end
        double restWindow = 0.0;
        double restDistance = 1e-3;
    } time;
    closures::Regularisation regularisation;  // defaults and ranges shared with the solver
    // Contacts of grains that come to rest below c_o (docs/physics.md,
    // "Settled contacts"); not the paper's model, off by default.
    struct SettledContacts {
        int active = 0;
        int restSpeed = 0;  // 1: grains moving faster than F w(c) are not at rest (rest_speed)
        int stiffOnset = 0;  // 1: a packing above c_o carries Eq. (13)'s increment from c* (stiff_onset)
        closures::SettledContactParameters coeffs;  // c_settled, dilation_strain; closures::validate
    } settledContacts;
    // The Coulomb friction of grains resting in cells below c_o (docs/numerics.md,
    // "Partly filled cells"), on by default.
    struct FilmFriction {
        int active = 1;
    } filmFriction;
    std::vector<double> bedProbes{0.02, 0.05, 0.075, 0.1, 0.15};
    struct Turbulence {
        std::string model = "laminar";  // laminar | LaunderSharma (Eqs. (5)-(6))
        closures::TurbulenceCoupling coupling;  // tau_c of Eq. (7), checked by closures::validate
        double k0 = 1e-8;               // initial k [m2/s2]
        double epsilon0 = 1e-8;         // initial epsilon [m2/s3]
    } turbulence;

    MeshLine meshX() const;
    MeshLine meshY() const;
    int cellsX() const;
    int cellsY() const;
    // "300 x 100 cells of 0.001 m", and where they grow when graded
    std::string gridDescription() const;
    // Shear dilation of a column (not a pile, which starts at Eq. (13)'s
    // equilibrium): 0/cContactOnset is written
    bool shearDilation() const;
};

// Reads `path`, applies `overrides` ("key=value" or "section.key=value"),
// validates. Throws InputError naming the file, the key and the allowed
// values or range.
CaseSpec readCaseSpec(const std::filesystem::path& path, const std::vector<std::string>& overrides);

// One key of a case spec as `collapse spec` prints it and docs/spec-keys.md
// lists it: the table the spec is read and checked by.
struct SpecKey {
    std::string name;          // "section.key"
    std::string type;          // number, integer, switch, choice, text or list
    std::string defaultValue;  // with no entry in the file
    std::string allowed;       // the range or the choices, as errors state them
    std::string meaning;       // one line, with its unit and equation
    std::string entry;         // where the generated case carries it ("file: keyword"), or ""
};
const std::vector<SpecKey>& specKeys();

// The settled-contact coefficients the solver reads from the case: the
// spec's, with its rest_speed and stiff_onset switches applied.
closures::SettledContactParameters settledContactParameters(const CaseSpec& spec);

// Whether `length` is a whole number of cells of size `cell` (to 1e-6 of a cell).
bool isMultiple(double length, double cell);

// The value of the numeric key `key` ("b" or "model.b") in `spec`; throws
// InputError for a key that is not a number of the spec.
double specValue(const CaseSpec& spec, const std::string& key);

// Every key with its resolved value, one "section.key = value" per line in a
// fixed order: the record of what a case directory was generated from.
std::string canonicalText(const CaseSpec& spec);

}  // namespace gc
