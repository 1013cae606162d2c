#include "casegen/CaseWriter.hpp"

#include "common/Errors.hpp"
#include "common/Table.hpp"

#include "closures/SolidStress.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>
#include <sstream>

namespace gc {

namespace fs = std::filesystem;

std::string foamHeader(const CaseSpec& s, const char* cls, const char* object) {
    return fmt::format(
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "  granular-collapse case '{}', written by `collapse generate`\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       {};\n"
        "    object      {};\n}}\n\n",
        s.name, cls, object);
}

std::string blockMeshDict(const CaseSpec& s) {
    const double L = s.geometry.tankLength, H = s.geometry.tankHeight, D = s.cellSize;
    const MeshLine x = s.meshX(), y = s.meshY();
    return foamHeader(s, "dictionary", "blockMeshDict") + fmt::format(
        "// Tank {0:g} m x {1:g} m (2-D), {5}; the column is set by setFields.\n"
        "vertices\n(\n    (0 0 0) ({0:.10g} 0 0) ({0:.10g} {1:.10g} 0) (0 {1:.10g} 0)\n"
        "    (0 0 {2:.10g}) ({0:.10g} 0 {2:.10g}) ({0:.10g} {1:.10g} {2:.10g}) (0 {1:.10g} {2:.10g})\n);\n\n"
        "blocks ( hex (0 1 2 3 4 5 6 7) ({3} {4} 1) simpleGrading ({6} {7} 1) );\n\n"
        "boundary\n(\n    bottom {{ type wall; faces ( (0 1 5 4) ); }}\n"
        "    leftWall {{ type wall; faces ( (0 4 7 3) ); }}\n"
        "    rightWall {{ type wall; faces ( (1 2 6 5) ); }}\n"
        "    top {{ type wall; faces ( (3 7 6 2) ); }}\n"
        "    frontAndBack {{ type empty; faces ( (0 3 2 1) (4 5 6 7) ); }}\n);\n",
        L, H, D, x.cells(), y.cells(), s.gridDescription(), x.grading(), y.grading());
}

std::string columnSetFieldsDict(const CaseSpec& s, const std::string& outside,
                                const std::string& inside) {
    return foamHeader(s, "dictionary", "setFieldsDict") + fmt::format(
        "defaultFieldValues ( {} );\nregions\n(\n    boxToCell\n    {{\n"
        "        box (0 0 -1) ({:.10g} {:.10g} 1);\n"
        "        fieldValues ( {} );\n    }}\n);\n",
        outside, s.geometry.columnWidth, s.geometry.columnHeight, inside);
}

std::string pressureReferencePoint(const CaseSpec& s) {
    return fmt::format("({:.10g} {:.10g} {:.10g})", s.geometry.tankLength - 0.5 * s.cellSize,
                       s.geometry.tankHeight - 0.5 * s.cellSize, 0.5 * s.cellSize);
}

std::string gravityField(const CaseSpec& s) {
    return foamHeader(s, "uniformDimensionedVectorField", "g") +
           fmt::format("dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 {:.10g} 0);\n",
                       -s.material.g);
}

namespace {

std::string fieldWithInternal(const CaseSpec& s, const char* cls, const char* name,
                              const char* dims, const std::string& internalField,
                              const std::string& patches) {
    return foamHeader(s, cls, name) + fmt::format(
        "dimensions      {};\ninternalField   {};\nboundaryField\n{{\n{}"
        "    frontAndBack {{ type empty; }}\n}}\n",
        dims, internalField, patches);
}

}  // namespace

std::string foamField(const CaseSpec& s, const char* cls, const char* name, const char* dims,
                      const char* value, const std::string& patches) {
    return fieldWithInternal(s, cls, name, dims, fmt::format("uniform {}", value), patches);
}

namespace {

// f at every cell centre (x, y) [m], in blockMesh's order (x fastest)
template <class AtCentre>
std::vector<double> cellByCell(const CaseSpec& s, AtCentre f) {
    const auto xs = s.meshX().centres(), ys = s.meshY().centres();
    std::vector<double> values;
    values.reserve(xs.size() * ys.size());
    for (double y : ys) {
        for (double x : xs) values.push_back(f(x, y));
    }
    return values;
}

}  // namespace

std::vector<double> pileConcentration(const CaseSpec& s) {
    const auto& g = s.geometry;
    const double weight = (s.material.rhoS - s.material.rhoF) * s.material.g;
    return cellByCell(s, [&](double x, double y) {
        const double depth = g.columnHeight - g.pileSlope * x - y;
        return depth > 0 ? closures::elasticConcentration(weight * depth, s.model) : 0.0;
    });
}

std::vector<double> preparedOnsets(const CaseSpec& s) {
    const auto& g = s.geometry;
    // The submerged weight of the grains above a cell's centre, per unit area
    const double weight = (s.material.rhoS - s.material.rhoF) * s.material.g * g.ci;
    const bool dilatant = closures::dilatantPacking(g.ci, weight * g.columnHeight, s.model);
    const auto contacts = settledContactParameters(s);
    return cellByCell(s, [&](double x, double y) {
        const bool inColumn = dilatant && x < g.columnWidth && y < g.columnHeight;
        return inColumn ? closures::preparedOnset(g.ci, weight * (g.columnHeight - y), contacts, s.model) : s.model.c0;
    });
}

double shedBoundary(const CaseSpec& spec) { return spec.geometry.columnWidth + 0.005; }

// The function object names it with OpenFOAM's %g-like Foam::name.
std::string shedColumn(const CaseSpec& spec) { return fmt::format("solid_beyond(x={:g})", shedBoundary(spec)); }

namespace {

const char* kSpecRecord = "case-spec.ini";

// A spec switch (0 or 1) as an OpenFOAM dictionary's yes or no
const char* foamSwitch(int value) { return value == 1 ? "yes" : "no"; }

// This build's library by absolute path (dlopen of a bare name searches only
// LD_LIBRARY_PATH); the bare name when built without OpenFOAM.
std::string functionObjectsLibrary() {
#ifdef GC_FUNCTION_OBJECTS_DEFAULT
    return GC_FUNCTION_OBJECTS_DEFAULT;
#else
    return "libgranularCollapseFunctionObjects.so";
#endif
}

std::string controlDict(const CaseSpec& s) {
    const auto& t = s.time;
    return foamHeader(s, "dictionary", "controlDict") + fmt::format(
        "application     granularTwoPhaseFoam;\nstartFrom       latestTime;\nstartTime       0;\n"
        "stopAt          endTime;\nendTime         {:.10g};\ndeltaT          {:.10g};\n"
        "writeControl    adjustableRunTime;\nwriteInterval   {:.10g};\npurgeWrite      0;\n"
        "writeFormat     ascii;\nwritePrecision  8;\ntimeFormat      general;\ntimePrecision   6;\n"
        "runTimeModifiable yes;\n\nadjustTimeStep  yes;\nmaxCo           {:.10g};\n"
        "maxCoDense      {:.10g};\nmaxDeltaC       {:.10g};\nmaxDeltaT       {:.10g};\n"
        "minDeltaT       {:.10g};\n\n"
        "functions\n{{\n    collapse\n    {{\n        type            collapseDiagnostics;\n"
        "        libs            (\"{}\");\n"
        "        writeControl    adjustableRunTime;\n        writeInterval   {:.10g};\n"
        "        c               c;\n        p               p;\n        rhoF            {:.10g};\n"
        "        rhoS            {:.10g};\n        levels          (0.5 0.1);\n"
        "        bedProbes       ({:.10g});\n        solidBeyond     {:.10g};\n"
        "        restWindow      {:.10g};\n        restDistance    {:.10g};\n    }}\n}}\n",
        t.end, std::min(1e-5, t.maxDeltaT), t.writeInterval, t.maxCo, t.maxCoDense, t.maxDeltaC,
        t.maxDeltaT, t.minDeltaT, functionObjectsLibrary(), t.diagnosticsInterval, s.material.rhoF,
        s.material.rhoS, fmt::join(s.bedProbes, " "), shedBoundary(s), t.restWindow, t.restDistance);
}

// The column is set by setFields on a zero c; a pile is written into 0/c
// and setFields leaves it alone.
std::string setFieldsDict(const CaseSpec& s) {
    if (s.geometry.deposit == "pile") {
        return foamHeader(s, "dictionary", "setFieldsDict") +
               "// The pile is in 0/c (collapse generate).\ndefaultFieldValues ( );\nregions ( );\n";
    }
    return columnSetFieldsDict(s, "volScalarFieldValue c 0",
                               fmt::format("volScalarFieldValue c {:.10g}", s.geometry.ci));
}

constexpr const char* kScalarPatches = "    \".*\" { type zeroGradient; }\n";

// A dimensionless field given cell by cell, zero gradient on every wall
std::string dimensionlessField(const CaseSpec& s, const char* name, const std::vector<double>& values) {
    return fieldWithInternal(
        s, "volScalarField", name, "[0 0 0 0 0 0 0]",
        fmt::format("nonuniform List<scalar>\n{}\n(\n{:.10g}\n)", values.size(), fmt::join(values, "\n")),
        kScalarPatches);
}

std::string concentrationField(const CaseSpec& s) {
    if (s.geometry.deposit == "column") {
        return foamField(s, "volScalarField", "c", "[0 0 0 0 0 0 0]", "0", kScalarPatches);
    }
    return dimensionlessField(s, "c", pileConcentration(s));
}

// Shear dilation: the column starts from the onset at which its contacts
// carry it; setFields leaves the field alone.
std::string contactOnsetField(const CaseSpec& s) {
    return dimensionlessField(s, "cContactOnset", preparedOnsets(s));
}

// c is advected with the bounded vanLeer01 scheme: upwind's numerical
// diffusion made H and L strongly grid-dependent (docs/numerics.md).
std::string fvSchemes(const CaseSpec& s) {
    return foamHeader(s, "dictionary", "fvSchemes") +
           "ddtSchemes      { default Euler; }\ngradSchemes     { default Gauss linear; }\n"
           "divSchemes\n{\n    default         none;\n    div(phisNonElastic,c) Gauss vanLeer01;\n"
           "    div(phis,Us)    Gauss upwind;\n    div(phif,Uf)    Gauss upwind;\n"
           "    div(alphaPhif,k) Gauss upwind;\n    div(alphaPhif,epsilon) Gauss upwind;\n"
           "    div((muS*dev2(T(grad(Us))))) Gauss linear;\n"
           "    div((muF*dev2(T(grad(Uf))))) Gauss linear;\n}\n"
           "laplacianSchemes { default Gauss linear corrected; }\n"
           "interpolationSchemes { default linear; }\nsnGradSchemes   { default corrected; }\n";
}

// GAMG on p_rgh: the pressure solve was half of the instructions with PCG
// (docs/performance.md). The mixture momentum predictor with SIMPLEC
// (consistent): the outer loop converges in 3 iterations; without the
// predictor it converged ever more slowly as the grid was refined
// (docs/numerics.md). time.mixture_predictor = 0 turns both off. The
// velocity solves of the outer iterations before the last stop at 1 % of
// their initial residual: they were half of a step's time, solved to 1e-9
// in an iteration whose result the next one replaces (docs/performance.md).
// fluxMemory: the share of the old face flux a step keeps (fluxMemory.H).
// nQuietOuterCorrectors: the outer iterations of a step once the dense
// packing changes slowly (packingPimpleControl.H), written only when on.
std::string quietOuterControls(const CaseSpec& s) {
    if (s.time.quietOuterCorrectors == 0) return "";
    return fmt::format("    nQuietOuterCorrectors {};\n    quietDeltaC         {:.10g};\n",
                       s.time.quietOuterCorrectors, s.time.quietDeltaC);
}

std::string fvSolution(const CaseSpec& s) {
    const char* predictor = foamSwitch(s.time.mixturePredictor);
    return foamHeader(s, "dictionary", "fvSolution") + fmt::format(
        "solvers\n{{\n"
        "    \"c(Final)?\" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }}\n"
        "    p_rgh {{ solver GAMG; smoother GaussSeidel; tolerance {:.10g}; relTol 0.01; }}\n"
        "    p_rghFinal {{ $p_rgh; relTol 0; }}\n"
        "    \"(Us|Uf)\" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-9; relTol 0.01; }}\n"
        "    \"(Us|Uf)Final\" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-9; relTol 0; }}\n"
        "    \"(k|epsilon)(Final)?\" {{ solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0; }}\n"
        "}}\n\nPIMPLE\n{{\n    nOuterCorrectors    {};\n{}    nCorrectors         {};\n"
        "    nNonOrthogonalCorrectors 0;\n    momentumPredictor   {};\n"
        "    predictorResidual   {};\n    predictorRelaxation {:.10g};\n"
        "    consistent          {};\n    fluxMemory          {};\n"
        "    p_rghRefPoint       {};\n    p_rghRefValue       0;\n}}\n",
        s.time.pressureTolerance, s.time.outerCorrectors, quietOuterControls(s), s.time.pressureCorrectors, predictor,
        s.time.predictorFaceResidual == 1 ? "face" : "cell", s.time.predictorRelaxation, predictor,
        s.time.fluxMemory == 1 ? "courant" : "relative",
        pressureReferencePoint(s));
}

std::string granularProperties(const CaseSpec& s) {
    const auto& m = s.model;
    const auto& r = s.regularisation;
    const std::string type = closures::openFoamTypeOf(s.responseTimeModel);
    return foamHeader(s, "dictionary", "granularProperties") + fmt::format(
        "rho_f   {:.10g};\nnu_f    {:.10g};\nrho_s   {:.10g};\nd       {:.10g};\n\n"
        "a {:.10g}; b {:.10g}; I_o {:.10g}; eta_1 {:.10g}; eta_2 {:.10g};\n"
        "c_o {:.10g}; c_c {:.10g}; c_rcp {:.10g}; K {:.10g}; chi {:.10g}; C_e3 {:.10g}; sigma_c {:.10g};\n\n"
        "particleResponseTime\n{{\n    type    {};\n"
        "    {}Coeffs {{ n {:.10g}; a_E {:.10g}; b_E {:.10g}; c_m {:.10g}; }}\n}}\n\n"
        "fluidTurbulence\n{{\n    type    {};\n    {}Coeffs {{ tau_c {:.10g}; }}\n}}\n\n"
        "D_small     {:.10g};\nnu_max      {:.10g};\nc_gap       {:.10g};\nc_residual  {:.10g};\n"
        "packing_compression       {:.10g};\npacking_compression_cells {};\n\n"
        "settledContacts\n{{\n    active      {};\n    c_settled   {:.10g};\n"
        "    dilation_strain {:.10g};\n    rest_shear_factor {:.10g};\n    rest_speed  {};\n    stiff_onset {};\n"
        "    rest_lateral_ratio {:.10g};\n    peak_friction {:.10g};\n    peak_strain {:.10g};\n}}\n\n"
        "filmFriction\n{{\n    active      {};\n}}\n",
        s.material.rhoF, s.material.nuF, s.material.rhoS, s.material.d, m.a, m.b, m.I0, m.eta1,
        m.eta2, m.c0, m.cc, m.crcp, m.K, m.chi, m.Ce3, m.sigmaC, type, type, m.tauP.n, m.tauP.aE,
        m.tauP.bE, m.tauP.cm, s.turbulence.model, s.turbulence.model, s.turbulence.coupling.tauC,
        r.DSmall, r.nuMax, r.cGap, r.cResidual, r.packingCompression, r.packingCompressionCells,
        foamSwitch(s.settledContacts.active), s.settledContacts.coeffs.cSettled,
        s.settledContacts.coeffs.dilationStrain, s.settledContacts.coeffs.restShearFactor,
        foamSwitch(s.settledContacts.restSpeed), foamSwitch(s.settledContacts.stiffOnset),
        s.settledContacts.coeffs.restLateralRatio, s.settledContacts.coeffs.peakFriction,
        s.settledContacts.coeffs.peakStrain, foamSwitch(s.filmFriction.active));
}

// Launder-Sharma: k = epsilon tilde = 0 on no-slip walls (small values, as
// both divide), zero gradient under the slipping lid.
void addTurbulenceFields(const CaseSpec& s, std::map<std::string, std::string>& files) {
    const auto patches = [](double wall) {
        return fmt::format("    \"(bottom|leftWall|rightWall)\" {{ type fixedValue; value uniform {:.10g}; }}\n"
                           "    top {{ type zeroGradient; }}\n",
                           wall);
    };
    const std::string k0 = fmt::format("{:.10g}", s.turbulence.k0);
    const std::string eps0 = fmt::format("{:.10g}", s.turbulence.epsilon0);
    files["0/k"] = foamField(s, "volScalarField", "k", "[0 2 -2 0 0 0 0]", k0.c_str(), patches(1e-15));
    files["0/epsilon"] =
        foamField(s, "volScalarField", "epsilon", "[0 2 -3 0 0 0 0]", eps0.c_str(), patches(1e-15));
}

}  // namespace

std::map<std::string, std::string> caseFiles(const CaseSpec& s) {
    std::map<std::string, std::string> files{
        {"system/controlDict", controlDict(s)},
        {"system/blockMeshDict", blockMeshDict(s)},
        {"system/setFieldsDict", setFieldsDict(s)},
        {"system/fvSchemes", fvSchemes(s)},
        {"system/fvSolution", fvSolution(s)},
        {"constant/g", gravityField(s)},
        {"constant/granularProperties", granularProperties(s)},
        {"0/c", concentrationField(s)},
        {"0/p_rgh", foamField(s, "volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "0", kScalarPatches)},
        // Sect. 2.4: solid no-slip at the bed, slip on the side walls; fluid
        // no-slip (laminar) on bed and walls; rigid lid, slip.
        {"0/Us", foamField(s, "volVectorField", "Us", "[0 1 -1 0 0 0 0]", "(0 0 0)",
                       "    bottom { type noSlip; }\n"
                       "    \"(leftWall|rightWall|top)\" { type slip; }\n")},
        {"0/Uf", foamField(s, "volVectorField", "Uf", "[0 1 -1 0 0 0 0]", "(0 0 0)",
                       "    \"(bottom|leftWall|rightWall)\" { type noSlip; }\n"
                       "    top { type slip; }\n")},
        {kSpecRecord, canonicalText(s)},
        // The marker ParaView's OpenFOAM reader opens the case by (empty; it
        // reads the decomposed case too, "Case Type: Decomposed Case")
        {s.name + ".foam", ""},
    };
    if (s.turbulence.model != "laminar") addTurbulenceFields(s, files);
    if (s.shearDilation()) files["0/cContactOnset"] = contactOnsetField(s);
    return files;
}

namespace {

std::string firstDifference(const std::string& a, const std::string& b) {
    std::istringstream la(a), lb(b);
    for (std::string x, y; std::getline(la, x);) {
        if (!std::getline(lb, y) || x != y) return fmt::format("'{}' (now '{}')", y, x);
    }
    return "?";
}

}  // namespace

void writeCaseFiles(const std::map<std::string, std::string>& files, const fs::path& dir) {
    for (const auto& [relative, text] : files) {
        fs::create_directories((dir / relative).parent_path());
        writeFileAtomically(dir / relative, text);
    }
}

WriteOutcome writeCase(const CaseSpec& spec, const fs::path& dir) {
    const auto files = caseFiles(spec);
    const fs::path record = dir / kSpecRecord;
    if (fs::exists(dir)) {
        if (!fs::exists(record)) {
            throw InputError(fmt::format(
                "{} exists and is not a generated case (no {}): choose another --out", dir.string(),
                kSpecRecord));
        }
        const std::string previous = readTextFile(record);
        if (previous == files.at(kSpecRecord)) return WriteOutcome::Unchanged;
        throw InputError(fmt::format(
            "{} was generated from other parameters: {} differs; remove it or choose another --out",
            dir.string(), firstDifference(files.at(kSpecRecord), previous)));
    }
    const fs::path staging = dir.string() + ".tmp";
    fs::remove_all(staging);
    writeCaseFiles(files, staging);
    fs::rename(staging, dir);  // the case appears whole or not at all
    return WriteOutcome::Written;
}

}  // namespace gc
