// Case specs: parsing, overrides, validation messages; case generation:
// determinism, the refusal to overwrite another spec's case.
#include "casegen/CaseWriter.hpp"
#include "closures/SettledContacts.hpp"
#include "closures/SolidStress.hpp"
#include "common/Errors.hpp"
#include "spec/CaseSpec.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const fs::path kCases = fs::path(GC_SOURCE_DIR) / "cases";

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("gc-spec-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

fs::path writeSpec(const std::string& name, const std::string& text) {
    const fs::path p = scratch(name) / "spec.ini";
    std::ofstream(p) << text;
    return p;
}

std::string errorOf(const fs::path& spec, const std::vector<std::string>& overrides = {}) {
    try {
        gc::readCaseSpec(spec, overrides);
    } catch (const gc::InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

TEST(CaseSpec, TheThreeTable2CasesParse) {
    const auto loose = gc::readCaseSpec(kCases / "case2-loose.ini", {});
    EXPECT_DOUBLE_EQ(loose.geometry.ci, 0.553);
    EXPECT_DOUBLE_EQ(loose.material.rhoF, 1010);
    EXPECT_EQ(loose.cellsX(), 150);
    EXPECT_EQ(loose.cellsY(), 30 + 7 + 5) << "2 mm to y = 6 cm, 7 growing to 4 mm, 5 under the lid";
    EXPECT_EQ(loose.responseTimeModel, gc::closures::ResponseTimeModel::LeeHuangPiecewise);
    EXPECT_EQ(loose.bedProbes.size(), 5u);
    const auto dense = gc::readCaseSpec(kCases / "case3-dense.ini", {});
    EXPECT_DOUBLE_EQ(dense.geometry.ci, 0.58);
    EXPECT_DOUBLE_EQ(dense.geometry.columnHeight, 0.042);
    const auto dry = gc::readCaseSpec(kCases / "case1-dry.ini", {});
    EXPECT_DOUBLE_EQ(dry.material.rhoF, 1);
    EXPECT_DOUBLE_EQ(dry.material.nuF, 1e-5);
}

TEST(CaseSpec, OverridesByBareOrFullKey) {
    const auto s = gc::readCaseSpec(kCases / "case2-loose.ini",
                                    {"b=3", "model.K=1e9", "tau_p.model=rz", "cell_size=0.005"});
    EXPECT_DOUBLE_EQ(s.model.b, 3);
    EXPECT_DOUBLE_EQ(s.model.K, 1e9);
    EXPECT_EQ(s.responseTimeModel, gc::closures::ResponseTimeModel::RichardsonZaki);
    EXPECT_EQ(s.cellsX(), 60);
}

TEST(CaseSpec, UnknownKeyNamesFileKeyAndNearestValidOne) {
    const auto spec = writeSpec("unknown", "[model]\nbb = 2\n");
    const std::string e = errorOf(spec);
    EXPECT_NE(e.find("spec.ini: unknown key 'model.bb' (did you mean 'model.b'?)"), std::string::npos)
        << e;
    EXPECT_NE(errorOf(kCases / "case2-loose.ini", {"nuMaxx=2"}).find("--set: unknown key 'nuMaxx'"),
              std::string::npos);
}

TEST(CaseSpec, OutOfRangeValuesNameKeyAndRange) {
    const fs::path loose = kCases / "case2-loose.ini";
    EXPECT_NE(errorOf(loose, {"c_i=0.59"}).find("geometry.c_i = 0.59 is out of range: allowed 0 < c_i < c_c (0.585)"),
              std::string::npos)
        << errorOf(loose, {"c_i=0.59"});
    EXPECT_NE(errorOf(loose, {"c_o=0.6"}).find("model.c_o = 0.6 is out of range: allowed 0 < c_o < c_c (0.585)"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"cell_size=0.007"}).find("mesh.cell_size = 0.007 is out of range"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"column_height=0.2"}).find("geometry.column_height"), std::string::npos);
    EXPECT_NE(errorOf(loose, {"b=abc"}).find("model.b = 'abc' is not a number"), std::string::npos);
    // OpenFOAM cannot read a scalar beyond 1e300: refused before a case is written
    EXPECT_NE(errorOf(loose, {"nu_f=1e308"}).find("material.nu_f = '1e308': allowed |value| <= 1e+300"),
              std::string::npos)
        << errorOf(loose, {"nu_f=1e308"});
    EXPECT_NO_THROW(gc::readCaseSpec(loose, {"tau_c=1e300"}));
    // The settled-contacts range is the closures' own, which the solver checks too
    EXPECT_NE(errorOf(loose, {"c_settled=0.6"}).find("settled_contacts.c_settled = 0.6 is out of range"),
              std::string::npos)
        << errorOf(loose, {"c_settled=0.6"});
    EXPECT_NE(errorOf(loose, {"rest_shear_factor=0"})
                  .find("settled_contacts.rest_shear_factor = 0 is out of range: allowed > 0"),
              std::string::npos)
        << errorOf(loose, {"rest_shear_factor=0"});
    EXPECT_NE(errorOf(loose, {"tau_p.model=stokes"}).find("valid models are rz, engelund, new, c1"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"bed=0.5"}).find("probes.bed = 0.5 is out of range"), std::string::npos);
    EXPECT_NE(errorOf(loose, {"turbulence.model=kOmega"})
                  .find("turbulence.model = 'kOmega': allowed laminar, LaunderSharma"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"tau_c=0"}).find("turbulence.tau_c = 0 is out of range: allowed > 0"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"b"}).find("--set b: expected key=value"), std::string::npos);
    // The name becomes <name>.foam in the case: no paths, no hidden file
    for (const char* name : {"case.name=../up", "case.name=", "case.name=.hidden", "case.name=a b"}) {
        EXPECT_NE(errorOf(loose, {name}).find("allowed a name of letters, digits, '-', '_' and '.'"),
                  std::string::npos)
            << name << ": " << errorOf(loose, {name});
    }
    EXPECT_NE(errorOf(loose, {"pile_slope=0.1"})
                  .find("geometry.pile_slope = 0.1 is out of range: allowed 0 unless deposit = pile"),
              std::string::npos)
        << errorOf(loose, {"pile_slope=0.1"});
    EXPECT_NE(errorOf(loose, {"deposit=heap"}).find("geometry.deposit = 'heap': allowed column, pile"),
              std::string::npos);
    EXPECT_NE(errorOf(kCases / "static-pile.ini", {"pile_slope=-0.1"})
                  .find("geometry.pile_slope = -0.1 is out of range: allowed >= 0"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"quiet_outer_correctors=1.5"})
                  .find("time.quiet_outer_correctors = 1.5 is out of range: allowed 0 (off) or a whole number >= 1"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"max_delta_c=0"})
                  .find("time.max_delta_c = 0 is out of range: allowed 0 < max_delta_c <= 1"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"packing_compression=-1"})
                  .find("regularisation.packing_compression = -1 is out of range: allowed >= 0"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"packing_compression_cells=1.5"})
                  .find("regularisation.packing_compression_cells = 1.5 is out of range: allowed a whole "
                        "number >= 1"),
              std::string::npos);
    EXPECT_NE(errorOf(loose, {"mixture_predictor=2"})
                  .find("time.mixture_predictor = 2 is out of range: allowed 0 or 1"),
              std::string::npos);
}

TEST(CaseWriter, SameSpecSameBytesAndANoOpSecondTime) {
    const auto spec = gc::readCaseSpec(kCases / "case2-loose.ini", {});
    EXPECT_EQ(gc::caseFiles(spec), gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {})));
    const fs::path dir = scratch("write") / "case";
    EXPECT_EQ(gc::writeCase(spec, dir), gc::WriteOutcome::Written);
    EXPECT_TRUE(fs::exists(dir / "system/controlDict"));
    EXPECT_TRUE(fs::exists(dir / "0/Us"));
    EXPECT_FALSE(fs::exists(dir.string() + ".tmp"));
    EXPECT_EQ(gc::writeCase(spec, dir), gc::WriteOutcome::Unchanged);
}

TEST(CaseWriter, RefusesACaseMadeFromOtherParameters) {
    const fs::path dir = scratch("other") / "case";
    gc::writeCase(gc::readCaseSpec(kCases / "case2-loose.ini", {}), dir);
    try {
        gc::writeCase(gc::readCaseSpec(kCases / "case2-loose.ini", {"K=1e9"}), dir);
        FAIL() << "overwrote a case of another spec";
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("generated from other parameters: 'model.K = 100000000'"),
                  std::string::npos)
            << e.what();
    }
    const fs::path plain = scratch("plain");
    EXPECT_THROW(gc::writeCase(gc::readCaseSpec(kCases / "case2-loose.ini", {}), plain), gc::InputError);
}

TEST(CaseWriter, DictionariesCarryTheSpecValues) {
    const auto spec = gc::readCaseSpec(kCases / "case3-dense.ini",
                                       {"tau_p.model=engelund", "a_E=2500", "packing_compression=1.5"});
    const auto files = gc::caseFiles(spec);
    EXPECT_NE(files.at("constant/granularProperties").find("type    Engelund;"), std::string::npos);
    EXPECT_NE(files.at("constant/granularProperties").find("packing_compression       1.5;"), std::string::npos);
    EXPECT_NE(files.at("constant/granularProperties").find("packing_compression_cells 4;"), std::string::npos);
    EXPECT_NE(files.at("constant/granularProperties").find("a_E 2500;"), std::string::npos);
    EXPECT_NE(files.at("system/setFieldsDict").find("box (0 0 -1) (0.06 0.042 1);"), std::string::npos);
    EXPECT_NE(files.at("system/setFieldsDict").find("volScalarFieldValue c 0.58 )"), std::string::npos);
    EXPECT_NE(files.at("system/blockMeshDict").find("(122 40 1)"), std::string::npos);
    EXPECT_NE(files.at("system/controlDict").find("endTime         12;"), std::string::npos);
    EXPECT_NE(files.at("system/controlDict").find("maxDeltaC       0.0005;"), std::string::npos);
}

TEST(CaseWriter, ShedShareStartsHalfACentimetrePastTheColumn) {
    const auto spec = gc::readCaseSpec(kCases / "case3-dense.ini", {"geometry.column_width=0.04"});
    EXPECT_NE(gc::caseFiles(spec).at("system/controlDict").find("solidBeyond     0.045;"), std::string::npos);
    EXPECT_EQ(gc::shedColumn(spec), "solid_beyond(x=0.045)");
}

TEST(CaseWriter, MixturePredictorSwitchesPredictorAndSimplecTogether) {
    const auto on = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {}));
    EXPECT_NE(on.at("system/fvSolution").find("momentumPredictor   yes;"), std::string::npos);
    EXPECT_NE(on.at("system/fvSolution").find("consistent          yes;"), std::string::npos);
    const auto off = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {"mixture_predictor=0"}));
    EXPECT_NE(off.at("system/fvSolution").find("momentumPredictor   no;"), std::string::npos);
    EXPECT_NE(off.at("system/fvSolution").find("consistent          no;"), std::string::npos);
}

TEST(CaseWriter, PressureCorrectorsAreTheSolvesOfEachOuterIteration) {
    const auto one = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {}));
    EXPECT_NE(one.at("system/fvSolution").find("nCorrectors         1;"), std::string::npos);
    const auto many = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {"pressure_correctors=12"}));
    EXPECT_NE(many.at("system/fvSolution").find("nCorrectors         12;"), std::string::npos);
    EXPECT_THROW(gc::readCaseSpec(kCases / "case2-loose.ini", {"pressure_correctors=0"}), gc::InputError);
}

TEST(CaseWriter, ThePressureToleranceOfTheSolves) {
    const auto base = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {}));
    EXPECT_NE(base.at("system/fvSolution").find("p_rgh { solver GAMG; smoother GaussSeidel; tolerance 1e-08;"),
              std::string::npos);
    const auto tight = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {"pressure_tolerance=1e-10"}));
    EXPECT_NE(tight.at("system/fvSolution").find("tolerance 1e-10; relTol 0.01; }\n    p_rghFinal { $p_rgh; relTol 0; }"),
              std::string::npos);
    EXPECT_THROW(gc::readCaseSpec(kCases / "case2-loose.ini", {"pressure_tolerance=0"}), gc::InputError);
    EXPECT_THROW(gc::readCaseSpec(kCases / "case2-loose.ini", {"pressure_tolerance=0.01"}), gc::InputError);
}

TEST(CaseWriter, ThePredictorsResidualAndItsRelaxation) {
    const auto cells = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {}));
    EXPECT_NE(cells.at("system/fvSolution").find("predictorResidual   cell;"), std::string::npos);
    const auto faces = gc::caseFiles(gc::readCaseSpec(
        kCases / "case2-loose.ini", {"predictor_face_residual=1", "predictor_relaxation=0.4"}));
    EXPECT_NE(faces.at("system/fvSolution").find("predictorResidual   face;\n    predictorRelaxation 0.4;"),
              std::string::npos);
    EXPECT_THROW(gc::readCaseSpec(kCases / "case2-loose.ini", {"predictor_relaxation=0"}), gc::InputError);
    EXPECT_THROW(gc::readCaseSpec(kCases / "case2-loose.ini", {"predictor_relaxation=1.5"}), gc::InputError);
}

TEST(CaseWriter, QuietOuterCorrectorsAreWrittenOnlyWhenOn) {
    const auto off = gc::caseFiles(
        gc::readCaseSpec(kCases / "case3-dense.ini", {"outer_correctors=9", "quiet_outer_correctors=0"}));
    EXPECT_NE(off.at("system/fvSolution").find("nOuterCorrectors    9;"), std::string::npos);
    EXPECT_EQ(off.at("system/fvSolution").find("Quiet"), std::string::npos)
        << "with quiet_outer_correctors 0 every step takes outer_correctors";
    const auto on = gc::caseFiles(
        gc::readCaseSpec(kCases / "case3-dense.ini", {"quiet_outer_correctors=2", "quiet_delta_c=2e-5"}));
    EXPECT_NE(on.at("system/fvSolution").find("nQuietOuterCorrectors 2;\n    quietDeltaC         2e-05;"),
              std::string::npos);
}

TEST(CaseWriter, TurbulenceModelAndItsFields) {
    const auto laminar = gc::caseFiles(gc::readCaseSpec(kCases / "case2-loose.ini", {"turbulence.model=laminar"}));
    EXPECT_NE(laminar.at("constant/granularProperties").find("type    laminar;"), std::string::npos);
    EXPECT_EQ(laminar.count("0/k"), 0u);
    const auto turbulent = gc::caseFiles(gc::readCaseSpec(
        kCases / "case2-loose.ini", {"turbulence.model=LaunderSharma", "turbulence.k=2e-8", "tau_c=0.5"}));
    EXPECT_NE(turbulent.at("constant/granularProperties").find("LaunderSharmaCoeffs { tau_c 0.5; }"),
              std::string::npos);
    EXPECT_NE(turbulent.at("0/k").find("internalField   uniform 2e-08;"), std::string::npos);
    EXPECT_EQ(turbulent.count("0/epsilon"), 1u);
}

TEST(CaseWriter, StaticPileCarriesItsWeightCellByCell) {
    // Pile of 3 cm at the wall, slope 0.3, cells of 2 mm: the cell at the
    // bed by the wall lies 3 cm - 0.3 mm - 1 mm = 28.7 mm below the surface
    const auto spec = gc::readCaseSpec(kCases / "static-pile.ini", {});
    const auto c = gc::pileConcentration(spec);
    ASSERT_EQ(c.size(), 150u * 50u);
    const double weight = (2500.0 - 1.0) * 9.81;
    EXPECT_NEAR(gc::closures::elasticPressure(c[0], spec.model), weight * 0.0287, 1e-6);
    // Row 0 ends where h(x) = 1 mm, x = 9.67 cm: cells 0..47 are in, 48 is not
    EXPECT_GT(c[47], spec.model.c0);
    EXPECT_DOUBLE_EQ(c[48], 0.0);
    // x fastest: cell (i = 0, j = 1) is 2 mm higher, 2 mm less deep
    EXPECT_NEAR(gc::closures::elasticPressure(c[150], spec.model), weight * 0.0267, 1e-6);
    EXPECT_DOUBLE_EQ(c[150 * 15], 0.0);  // y = 31 mm, above the pile
    const auto files = gc::caseFiles(spec);
    EXPECT_NE(files.at("0/c").find("internalField   nonuniform List<scalar>\n7500\n("),
              std::string::npos);
    EXPECT_NE(files.at("system/setFieldsDict").find("regions ( );"), std::string::npos);
    // pile_slope = 0: a flat bed from wall to wall, 2 cm deep: rows 0-9 in
    const auto bed = gc::pileConcentration(
        gc::readCaseSpec(kCases / "static-pile.ini", {"pile_slope=0", "column_height=0.02"}));
    EXPECT_GT(bed[150 * 9 + 149], spec.model.c0);
    EXPECT_DOUBLE_EQ(bed[150 * 9 + 149], bed[150 * 9]);
    EXPECT_DOUBLE_EQ(bed[150 * 10], 0.0);
    // The column cases keep setFields' box
    const auto column = gc::caseFiles(gc::readCaseSpec(kCases / "case1-dry.ini", {}));
    EXPECT_NE(column.at("0/c").find("internalField   uniform 0;"), std::string::npos);
    EXPECT_NE(column.at("system/setFieldsDict").find("boxToCell"), std::string::npos);
}

TEST(CaseWriter, WritesTheRestCriterionOfSettledContacts) {
    const auto dense = kCases / "case3-dense.ini";
    const auto byDefault = gc::caseFiles(gc::readCaseSpec(dense, {}));
    EXPECT_NE(byDefault.at("constant/granularProperties").find("rest_shear_factor 1;"), std::string::npos);
    const auto files = gc::caseFiles(gc::readCaseSpec(dense, {"settled_contacts.active=1", "rest_shear_factor=30"}));
    EXPECT_NE(files.at("constant/granularProperties").find("rest_shear_factor 30;"), std::string::npos);
    EXPECT_NE(byDefault.at("constant/granularProperties").find("rest_speed  no;"), std::string::npos);
    const auto bySpeed = gc::caseFiles(gc::readCaseSpec(dense, {"settled_contacts.active=1", "rest_speed=1"}));
    EXPECT_NE(bySpeed.at("constant/granularProperties").find("rest_speed  yes;"), std::string::npos);
}

TEST(CaseWriter, EndsTheRunOnceTheDepositIsAtRestWhenAsked) {
    const auto dense = kCases / "case3-dense.ini";
    const auto byDefault = gc::caseFiles(gc::readCaseSpec(dense, {}));
    EXPECT_NE(byDefault.at("system/controlDict").find("restWindow      0;"), std::string::npos) << "off";
    const auto files =
        gc::caseFiles(gc::readCaseSpec(dense, {"time.end=60", "rest_window=2", "rest_distance=5e-4"}));
    EXPECT_NE(files.at("system/controlDict").find("restWindow      2;\n        restDistance    0.0005;"),
              std::string::npos);
    // A window as long as the run could never close
    const std::string error = errorOf(dense, {"rest_window=12"});
    EXPECT_NE(error.find("time.rest_window = 12 is out of range: allowed 0 (off), or 0 < rest_window < time.end"),
              std::string::npos)
        << error;
    EXPECT_NE(errorOf(dense, {"rest_distance=0"}).find("time.rest_distance"), std::string::npos);
}

TEST(CaseWriter, StiffOnsetPreparesTheColumnForEquation13sIncrement) {
    const auto dense = kCases / "case3-dense.ini";
    EXPECT_NE(gc::caseFiles(gc::readCaseSpec(dense, {})).at("constant/granularProperties").find("stiff_onset no;"),
              std::string::npos)
        << "off by default";
    const auto spec = gc::readCaseSpec(dense, {"settled_contacts.active=1", "dilation_strain=3", "stiff_onset=1"});
    const auto onset = gc::preparedOnsets(spec);
    const int nx = spec.cellsX();
    // The law the solver reads: Eq. (13)'s increment from each onset carries
    // the packing above the cell's centre, 41 mm of it at the bed, 1 mm in the top row
    const auto contacts = gc::settledContactParameters(spec);
    ASSERT_TRUE(contacts.stiffOnset);
    const double weight = (2500.0 - 1010.0) * 9.81 * 0.58;
    EXPECT_NEAR(gc::closures::settledElasticPressure(0.58, onset[0], contacts, spec.model), weight * 0.041, 1e-6);
    EXPECT_NEAR(gc::closures::settledElasticPressure(0.58, onset[nx * 20 + 29], contacts, spec.model),
                weight * 0.001, 1e-6);
    EXPECT_GT(onset[0], 0.5799) << "a compression of about 1e-5, not the shifted law's 4e-3";
    EXPECT_DOUBLE_EQ(onset[30], spec.model.c0);
    EXPECT_NE(gc::caseFiles(spec).at("constant/granularProperties").find("stiff_onset yes;"), std::string::npos);
    // Without prepared contacts there is nothing for it to stiffen
    EXPECT_NE(errorOf(dense, {"settled_contacts.active=1", "stiff_onset=1"})
                  .find("settled_contacts.stiff_onset = 1 is out of range: allowed 0, or 1 with "
                        "settled_contacts.dilation_strain > 0"),
              std::string::npos);
}

TEST(CaseWriter, ShearDilationStartsTheColumnFromItsPreparedContacts) {
    const auto dense = kCases / "case3-dense.ini";
    EXPECT_EQ(gc::caseFiles(gc::readCaseSpec(dense, {})).count("0/cContactOnset"), 0u) << "off by default";
    const auto spec = gc::readCaseSpec(dense, {"settled_contacts.active=1", "dilation_strain=0.3"});
    const auto onset = gc::preparedOnsets(spec);
    const int nx = spec.cellsX();
    ASSERT_EQ(onset.size(), std::size_t(nx) * spec.cellsY());
    // Each column cell's contacts carry the 0.58 packing above its centre: at
    // the bed 41 mm of it, in the top row 1 mm; beside the column, c_o
    const double weight = (2500.0 - 1010.0) * 9.81 * 0.58;
    EXPECT_NEAR(gc::closures::settledElasticPressure(0.58, onset[0], spec.settledContacts.coeffs, spec.model), weight * 0.041, 1e-6);
    EXPECT_NEAR(gc::closures::settledElasticPressure(0.58, onset[nx * 20 + 29], spec.settledContacts.coeffs, spec.model), weight * 0.001, 1e-6);
    EXPECT_DOUBLE_EQ(onset[30], spec.model.c0);          // x = 6.1 cm
    EXPECT_DOUBLE_EQ(onset[nx * 21], spec.model.c0);     // y = 4.3 cm
    const auto files = gc::caseFiles(spec);
    EXPECT_NE(files.at("0/cContactOnset").find(fmt::format("internalField   nonuniform List<scalar>\n{}\n(", onset.size())),
              std::string::npos);
    EXPECT_NE(files.at("constant/granularProperties").find("dilation_strain 0.3;"), std::string::npos);
    // The loose column, 4.8 cm at 0.553: Eq. (13) from c_o carries 90 Pa of
    // the 380 at its bed; it contracts when sheared and starts from c_o
    const auto looseSpec =
        gc::readCaseSpec(kCases / "case2-loose.ini", {"settled_contacts.active=1", "dilation_strain=0.3"});
    const auto loose = gc::preparedOnsets(looseSpec);
    ASSERT_EQ(loose.size(), std::size_t(looseSpec.cellsX()) * looseSpec.cellsY());
    for (const double looseOnset : loose) EXPECT_EQ(looseOnset, looseSpec.model.c0);
    const double looseWeight = (2500.0 - 1010.0) * 9.81 * 0.553 * 0.047;
    EXPECT_LT(gc::closures::elasticPressure(0.553, looseSpec.model), 0.25 * looseWeight);
    // Without settled contacts there is no onset to keep
    EXPECT_NE(errorOf(dense, {"dilation_strain=0.3"})
                  .find("settled_contacts.dilation_strain = 0.3 is out of range: allowed 0 (off), or > 0 with "
                        "settled_contacts.active = 1"),
              std::string::npos)
        << errorOf(dense, {"dilation_strain=0.3"});
}

TEST(CaseWriter, RestLateralRatioReachesTheSolverAndNeedsAPreparedPacking) {
    const auto dense = kCases / "case3-dense.ini";
    EXPECT_NE(gc::caseFiles(gc::readCaseSpec(dense, {})).at("constant/granularProperties").find("rest_lateral_ratio 1;"),
              std::string::npos)
        << "isotropic by default";
    const auto spec =
        gc::readCaseSpec(dense, {"settled_contacts.active=1", "dilation_strain=3", "rest_lateral_ratio=0.6"});
    EXPECT_NE(gc::caseFiles(spec).at("constant/granularProperties").find("rest_lateral_ratio 0.6;"),
              std::string::npos);
    EXPECT_EQ(gc::settledContactParameters(spec).restLateralRatio, 0.6);
    EXPECT_NE(gc::caseFiles(spec).at("constant/granularProperties").find("peak_friction 0;"), std::string::npos)
        << "no peak friction by default";
    const auto peaked =
        gc::readCaseSpec(dense, {"settled_contacts.active=1", "dilation_strain=3", "peak_friction=4"});
    EXPECT_NE(gc::caseFiles(peaked).at("constant/granularProperties").find("peak_friction 4;"),
              std::string::npos);
    const auto unpeaked = errorOf(dense, {"settled_contacts.active=1", "peak_friction=4"});
    EXPECT_NE(unpeaked.find("settled_contacts.peak_friction = 4 is out of range: allowed 0 without a dilation "
                            "strain"),
              std::string::npos)
        << unpeaked;
    EXPECT_NE(gc::caseFiles(peaked).at("constant/granularProperties").find("peak_strain 0;"),
              std::string::npos)
        << "the peak follows the onset by default";
    const auto softened = gc::readCaseSpec(
        dense, {"settled_contacts.active=1", "dilation_strain=3", "peak_friction=8", "peak_strain=0.05"});
    EXPECT_NE(gc::caseFiles(softened).at("constant/granularProperties").find("peak_strain 0.05;"),
              std::string::npos);
    EXPECT_EQ(gc::settledContactParameters(softened).peakStrain, 0.05);
    const auto peakless = errorOf(dense, {"settled_contacts.active=1", "dilation_strain=3", "peak_strain=0.05"});
    EXPECT_NE(peakless.find("settled_contacts.peak_strain = 0.05 is out of range"), std::string::npos) << peakless;
    EXPECT_NE(peakless.find("peak friction"), std::string::npos) << peakless;
    const auto unprepared = errorOf(dense, {"settled_contacts.active=1", "rest_lateral_ratio=0.6"});
    EXPECT_NE(unprepared.find("settled_contacts.rest_lateral_ratio = 0.6 is out of range: allowed 1 without a "
                              "dilation strain"),
              std::string::npos)
        << unprepared;
    for (const char* bad : {"1.5", "0"}) {
        const auto error = errorOf(dense, {"settled_contacts.active=1", "dilation_strain=3",
                                           fmt::format("rest_lateral_ratio={}", bad)});
        EXPECT_NE(error.find(fmt::format("settled_contacts.rest_lateral_ratio = {} is out of range: allowed in (0, 1]", bad)),
                  std::string::npos)
            << error;
    }
}
