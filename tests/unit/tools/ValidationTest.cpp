// Reading a run's output back and the checks of `collapse validate`, on a
// synthetic run whose numbers are known.
#include "SyntheticRun.hpp"
#include "app/Collapse.hpp"
#include "common/Errors.hpp"
#include "results/RunResults.hpp"
#include "validation/Validation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kReference = fs::path(GC_SOURCE_DIR) / "reference-data";
using gc::test::kHeader;
using gc::test::syntheticRun;

std::map<std::string, gc::Check> byName(const std::vector<gc::Check>& checks) {
    std::map<std::string, gc::Check> m;
    for (const auto& c : checks) m.emplace(c.name, c);
    return m;
}

}  // namespace

TEST(RunResults, ReadsSeriesAndProfiles) {
    const auto r = gc::readRunResults(syntheticRun("read"));
    const auto L = r.series("L(c=0.5)");
    ASSERT_EQ(L.size(), 2u);
    EXPECT_DOUBLE_EQ(L[1].x, 0.66);
    EXPECT_DOUBLE_EQ(L[1].y, 0.10);
    ASSERT_NE(r.profileNear("0.5", 0.661, 0.005), nullptr);
    EXPECT_EQ(r.profileNear("0.5", 0.7, 0.005), nullptr);
    EXPECT_THROW(r.series("L(c=0.3)"), gc::InputError);
}

TEST(RunResults, AResumedRunReadsAsOne) {
    const fs::path run = syntheticRun("resumed");
    const fs::path later = run / "postProcessing/collapse/0.5";
    fs::create_directories(later);
    std::ofstream(later / "collapseDiagnostics.dat")
        << kHeader << "0.66\t0.032\t0.105\t0.04\t0.16\t0.554\t200\t-20\t180\t1\n";
    const auto L = gc::readRunResults(run).series("L(c=0.5)");
    ASSERT_EQ(L.size(), 2u);
    EXPECT_DOUBLE_EQ(L[1].y, 0.105);
}

TEST(RunResults, ARunRestartedFromTheSameTimeReadsItsLatestAttempt) {
    // Interrupted before its first write, a run restarts from 0 and
    // OpenFOAM, finding the first attempt's file, writes collapseDiagnostics_0.dat.
    const fs::path run = syntheticRun("restarted");
    std::ofstream(run / "postProcessing/collapse/0/collapseDiagnostics_0.dat")
        << kHeader << "0.01\t0.048\t0.061\t0.05\t0.062\t0.553\t250\t-40\t230\t1\n"
        << "0.66\t0.032\t0.107\t0.04\t0.16\t0.554\t200\t-20\t180\t1\n"
        << "1.32\t0.031\t0.13\t0.04\t0.2\t0.554\t200\t-20\t180\t1\n";
    const auto L = gc::readRunResults(run).series("L(c=0.5)");
    ASSERT_EQ(L.size(), 3u);
    EXPECT_DOUBLE_EQ(L[0].y, 0.061);
    EXPECT_DOUBLE_EQ(L[1].y, 0.107);
    EXPECT_DOUBLE_EQ(L[2].x, 1.32);
}

TEST(RunResults, NoOutputIsAnInputError) {
    EXPECT_THROW(gc::readRunResults(fs::path(::testing::TempDir()) / "gc-no-run"), gc::InputError);
}

TEST(Validation, PaperChecksAndNormsOnKnownNumbers) {
    const auto run = gc::readRunResults(syntheticRun("checks"));
    const auto paper = gc::loadPaperValues(kReference / "lee-huang-paper.csv");
    gc::MeasuredSeries profile{"loose.profile.0.66", gc::MeasuredSeries::Kind::Profile, "loose",
                               0.66, false, "", {{0.05, 0.022}}};  // simulated h(0.05) = 0.02
    auto checks = gc::buildChecks(run, {profile}, paper, "loose");
    const auto named = byName(checks);
    EXPECT_NEAR(named.at("paper_L@0.66").error, (0.111 - 0.10) / 0.111, 1e-12);
    EXPECT_NEAR(named.at("paper_H@0.66").error, 0.0, 1e-12);
    EXPECT_NEAR(named.at("profile_rms@0.66").error, 0.002, 1e-12);
    EXPECT_EQ(named.count("paper_L@1.32"), 0u);  // the run stops at 0.66 s
    EXPECT_NEAR(named.at("mass").error, 0.0, 1e-15);

    gc::applyTolerances(checks, {{"paper_L", 0.05}, {"paper_H", 0.01}});
    for (const auto& c : checks) {
        if (c.name == "paper_L@0.66") {
            EXPECT_FALSE(c.passed());
        } else if (c.name == "paper_H@0.66") {
            EXPECT_TRUE(c.passed());
        }
    }
    try {
        gc::applyTolerances(checks, {{"paper_X", 0.1}});
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no such check in this run; checks: paper_H@0.66"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Validation, TheTopIsCheckedWhereTheMeasuredSurfaceIsFlat) {
    const auto run = gc::readRunResults(syntheticRun("top-checks"));  // h(x) = 0.03 - 0.2 x at 0.66 s
    // Flat within 1 mm from the wall to x = 2 cm, then falling
    const gc::MeasuredSeries flat{"loose.profile.0.66", gc::MeasuredSeries::Kind::Profile, "loose", 0.66, false,
                                  "", {{0.0, 0.031}, {0.01, 0.0305}, {0.02, 0.0302}, {0.05, 0.02}}};
    auto named = byName(gc::buildChecks(run, {flat}, {}, "loose"));
    const auto& top = named.at("top_height@0.66");
    EXPECT_NEAR(top.reference, (0.031 + 0.0305 + 0.0302) / 3, 1e-12);
    EXPECT_NEAR(top.value, (0.03 + 0.028 + 0.026) / 3, 1e-12);
    EXPECT_NEAR(top.error, top.reference - top.value, 1e-12);
    EXPECT_NE(top.description.find("x <= 2.00 cm"), std::string::npos) << top.description;

    // The mean hides how far the corner has fallen: the worst point is x = 2 cm
    const auto& worst = named.at("top_worst@0.66");
    EXPECT_NEAR(worst.value, 0.026, 1e-12);
    EXPECT_NEAR(worst.reference, 0.0302, 1e-12);
    EXPECT_NEAR(worst.error, 0.0042, 1e-12);
    EXPECT_GT(worst.error, top.error);
    EXPECT_NE(worst.description.find("x = 2.00 of <= 2.00 cm"), std::string::npos) << worst.description;

    // A surface that falls from the wall on has no top to keep
    const gc::MeasuredSeries slope{"loose.profile.0.66", gc::MeasuredSeries::Kind::Profile, "loose", 0.66, false,
                                   "", {{0.0, 0.031}, {0.01, 0.0295}, {0.02, 0.028}}};
    named = byName(gc::buildChecks(run, {slope}, {}, "loose"));
    EXPECT_EQ(named.count("top_height@0.66"), 0u);
    EXPECT_EQ(named.count("top_worst@0.66"), 0u);
    EXPECT_EQ(named.count("profile_rms@0.66"), 1u);
}

TEST(Validation, DenseRunsAreCheckedForDilatancyHeightAndRunout) {
    const fs::path run = syntheticRun("dense-checks");
    std::ofstream(run / "postProcessing/collapse/0/collapseDiagnostics.dat")
        << kHeader << "0.01\t0.042\t0.06\t0.043\t0.062\t0.58\t10\t-9000\t-100\t1\n"
        << "0.5\t0.042\t0.061\t0.043\t0.065\t0.5678\t10\t-8000\t-90\t1\n"
        << "9\t0.0399\t0.12\t0.042\t0.15\t0.556\t10\t-100\t-1\t1\n";
    const auto paper = gc::loadPaperValues(kReference / "lee-huang-paper.csv");
    const auto named = byName(gc::buildChecks(gc::readRunResults(run), {}, paper, "dense"));
    const auto& cmax = named.at("paper_cmax@0.5");  // Sect. 4.3: 0.58 -> 0.565 within 0.5 s
    EXPECT_NEAR(cmax.error, (0.5678 - 0.565) / 0.565, 1e-12);
    EXPECT_EQ(gc::formatValue(cmax, cmax.value), "0.5678");
    const auto& H = named.at("paper_H@9");  // Sect. 4.6: H stays at H_i = 4.2 cm
    EXPECT_NEAR(H.error, (0.042 - 0.0399) / 0.042, 1e-12);
    EXPECT_EQ(gc::formatValue(H, H.reference), "4.20 cm");
    EXPECT_NEAR(named.at("paper_L@9").error, (0.135 - 0.12) / 0.135, 1e-12);  // Table 4
    EXPECT_EQ(named.count("paper_L01@1.32"), 0u);  // a loose check
}

TEST(Validation, ALongRunIsCheckedForWhereAndWhetherItsFrontStops) {
    const fs::path run = syntheticRun("rest-checks");
    std::ofstream(run / "postProcessing/collapse/0/collapseDiagnostics.dat")
        << kHeader << "0.01\t0.042\t0.06\t0.043\t0.062\t0.58\t10\t-9000\t-100\t1\n"
        << "6\t0.042\t0.10\t0.043\t0.14\t0.556\t10\t-300\t-1\t1\n"
        << "10\t0.042\t0.12\t0.043\t0.15\t0.556\t10\t-100\t-1\t1\n"
        << "12\t0.042\t0.13\t0.043\t0.16\t0.556\t10\t-100\t-1\t1\n";
    // At rest from 6 s: within 3 mm of its final 12.1 cm from then on
    const gc::MeasuredSeries front{"dense.front", gc::MeasuredSeries::Kind::Front, "dense", 0, false, "",
                                   {{1, 0.08}, {5, 0.115}, {6, 0.121}, {8, 0.1225}, {10, 0.121}}};
    auto named = byName(gc::buildChecks(gc::readRunResults(run), {front}, {}, "dense"));
    EXPECT_NEAR(named.at("final_L").error, 0.009, 1e-12);
    EXPECT_NEAR(named.at("final_L01").error, 0.039, 1e-12);
    const auto& motion = named.at("rest_motion@6-12");
    EXPECT_NEAR(motion.value, 0.03, 1e-12);
    EXPECT_EQ(gc::formatError(motion, motion.error), "3.00 cm");
    const auto& speed = named.at("end_speed");  // over 10-12 s
    EXPECT_NEAR(speed.value, 0.005, 1e-12);
    EXPECT_EQ(gc::formatValue(speed, speed.value), "5.00 mm/s");

    // A run that ends before the experiment has been at rest for a second is
    // not judged on it
    std::ofstream(run / "postProcessing/collapse/0/collapseDiagnostics.dat")
        << kHeader << "0.01\t0.042\t0.06\t0.043\t0.062\t0.58\t10\t-9000\t-100\t1\n"
        << "6.5\t0.042\t0.10\t0.043\t0.14\t0.556\t10\t-300\t-1\t1\n";
    named = byName(gc::buildChecks(gc::readRunResults(run), {front}, {}, "dense"));
    EXPECT_EQ(named.count("final_L"), 0u);
    EXPECT_EQ(named.count("end_speed"), 0u);
}

TEST(Validation, GrainsPastTheFineCellsOfAGradedGridFail) {
    const fs::path run = syntheticRun("fine-mesh");
    // L(c=0.1) 0.062 and 0.16 m, H(c=0.1) 0.05 and 0.04 m
    EXPECT_EQ(byName(gc::buildChecks(gc::readRunResults(run), {}, {}, "loose")).count("fine_mesh"), 0u)
        << "uniform cells: nothing to check";
    std::ofstream(run / "case-spec.ini") << "case.name = synthetic\nmesh.fine_length = 0.15\n"
                                         << "mesh.fine_height = 0.06\nmesh.coarse_cell_size = 0.004\n";
    const auto results = gc::readRunResults(run);
    EXPECT_NEAR(results.fineLength, 0.15, 1e-12);
    EXPECT_NEAR(results.fineHeight, 0.06, 1e-12);
    const auto past = byName(gc::buildChecks(results, {}, {}, "loose")).at("fine_mesh");
    EXPECT_NEAR(past.error, 0.01, 1e-12);
    EXPECT_FALSE(past.passed());
    EXPECT_EQ(gc::statusOf(past), "FAIL");
    std::ofstream(run / "case-spec.ini") << "case.name = synthetic\nmesh.fine_length = 0.18\n"
                                         << "mesh.fine_height = 0.06\nmesh.coarse_cell_size = 0.004\n";
    const auto within = byName(gc::buildChecks(gc::readRunResults(run), {}, {}, "loose")).at("fine_mesh");
    EXPECT_DOUBLE_EQ(within.error, 0.0);
    EXPECT_TRUE(within.passed());
}

TEST(Validation, CommandExitsNonZeroWhenAToleranceFails) {
    const fs::path run = syntheticRun("cli");
    const std::string experiments = GC_REFERENCE_DATA_DIR;
    if (!fs::is_directory(experiments)) GTEST_SKIP() << "no reference data at " << experiments;
    std::ostringstream out, err;
    gc::cli::Context ctx{out, err};
    const std::vector<std::string> base{"validate", run.string(), "--packing", "loose",
                                        "--experiments", experiments};
    auto args = base;
    EXPECT_EQ(gc::cli::run(args, ctx), 0) << err.str();
    EXPECT_NE(out.str().find("paper_L@0.66"), std::string::npos);
    args.insert(args.end(), {"--tolerance", "paper_L=0.05"});
    EXPECT_EQ(gc::cli::run(args, ctx), static_cast<int>(gc::ExitCode::Failure));
    EXPECT_NE(err.str().find("validation failed: 1 of"), std::string::npos) << err.str();
    args = base;
    args[1] = (fs::path(::testing::TempDir()) / "gc-nothing").string();
    EXPECT_EQ(gc::cli::run(args, ctx), static_cast<int>(gc::ExitCode::InvalidInput));
}
