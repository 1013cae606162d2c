// The CLI: the closures commands' values and output formats, argument files,
// and every kind of bad argument with its message and exit status.
#include "app/Collapse.hpp"
#include "common/Errors.hpp"
#include "common/Process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

struct Result {
    int code;
    std::string out;
    std::string err;
};

Result collapse(std::vector<std::string> args) {
    std::ostringstream out, err;
    gc::cli::Context ctx{out, err};
    const int code = gc::cli::run(args, ctx);
    return {code, out.str(), err.str()};
}

constexpr int kUsage = static_cast<int>(gc::ExitCode::Usage);
constexpr int kInvalid = static_cast<int>(gc::ExitCode::InvalidInput);

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// What `collapse generate` wrote for a case spec and the arguments after it,
// read back from the case's record of its spec (empty when it failed).
std::string generatedSpec(const std::filesystem::path& dir, const std::string& spec,
                          const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"generate", (std::filesystem::path(GC_SOURCE_DIR) / "cases" / spec).string(),
                                     "--out", (dir / "case").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::filesystem::remove_all(dir / "case");
    if (collapse(args).code != 0) return {};
    return readText(dir / "case" / "case-spec.ini");
}

}  // namespace

TEST(Cli, TaupPrintsTheEquationValue) {
    const auto r = collapse({"closures", "taup", "--model", "rz", "--c", "0.01", "--rep", "0.1"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("tau_p* = 0.0530004"), std::string::npos) << r.out;
}

TEST(Cli, TaupJson) {
    const auto r = collapse(
        {"closures", "taup", "--model", "engelund", "--c", "0.01", "--rep", "0.1", "--json"});
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, "{\"model\": \"engelund\", \"c\": 0.01, \"Re_p\": 0.1, \"n\": 4.65, "
                     "\"tau_p_star\": 1.162790698}\n");
}

TEST(Cli, CriticalConcentrationJsonListsBothRoots) {
    const auto r = collapse({"closures", "cr", "--rep", "0.1", "--json"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("\"c_r\": 0.548"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"roots\": [0.0658"), std::string::npos) << r.out;
}

TEST(Cli, TableWritesCsvOverConcentration) {
    const auto r = collapse({"closures", "table", "--from", "0", "--to", "0.5", "--points", "3"});
    EXPECT_EQ(r.code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string header, first;
    std::getline(lines, header);
    std::getline(lines, first);
    EXPECT_EQ(header, "c,Re_p,tau_p_star_rz,tau_p_star_engelund,tau_p_star_new,tau_p_star_c1");
    EXPECT_EQ(first.rfind("0,0.1,", 0), 0u) << first;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4);
}

TEST(Cli, TableOfCriticalConcentrationMarksMissingLowerRoot) {
    const auto r = collapse({"closures", "table", "--quantity", "cr", "--vary", "rep", "--from",
                             "9", "--to", "10", "--points", "2"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("9,NaN,0.545"), std::string::npos) << r.out;
}

TEST(Cli, UnknownCommandSuggestsTheNearestOne) {
    const auto r = collapse({"closures", "tuap"});
    EXPECT_EQ(r.code, kUsage);
    EXPECT_NE(r.err.find("unknown command 'tuap' (did you mean 'taup'?)"), std::string::npos)
        << r.err;
}

TEST(Cli, NoCommandIsAUsageError) {
    EXPECT_EQ(collapse({}).code, kUsage);
    EXPECT_EQ(collapse({"closures"}).code, kUsage);
}

TEST(Cli, MissingAndUnknownOptionsAreUsageErrors) {
    auto r = collapse({"closures", "taup", "--model", "rz", "--c", "0.5"});
    EXPECT_EQ(r.code, kUsage);
    EXPECT_NE(r.err.find("'--rep' is required"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("usage: collapse closures taup"), std::string::npos) << r.err;
    r = collapse({"closures", "cr", "--rep", "1", "--bogus"});
    EXPECT_EQ(r.code, kUsage);
    r = collapse({"closures", "cr", "--rep", "abc"});
    EXPECT_EQ(r.code, kUsage);
    EXPECT_NE(r.err.find("invalid"), std::string::npos) << r.err;
}

TEST(Cli, ValuesOutOfRangeAreInvalidInput) {
    auto r = collapse({"closures", "taup", "--model", "rz", "--c", "1.2", "--rep", "0.1"});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_EQ(r.err, "collapse: error: --c = 1.2 is out of range: allowed 0 <= c < 1\n");
    r = collapse({"closures", "taup", "--model", "stokes", "--c", "0.2", "--rep", "0.1"});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_NE(r.err.find("valid models are rz, engelund, new, c1"), std::string::npos);
    r = collapse({"closures", "cr", "--rep", "-1"});
    EXPECT_EQ(r.code, kInvalid);
    const std::vector<std::vector<std::string>> badExponent = {
        {"closures", "taup", "--model", "rz", "--c", "0.1", "--rep", "0.1", "--n", "0"},
        {"closures", "cr", "--rep", "0.1", "--n", "0"},
        {"closures", "table", "--n", "0"},
        {"closures", "plot", "--out-dir", ::testing::TempDir() + "/gc-bad-n", "--n", "0"},
    };
    for (const auto& args : badExponent) {
        r = collapse(args);
        EXPECT_EQ(r.code, kInvalid) << args[1] << ": " << r.err;
        EXPECT_NE(r.err.find("parameter 'n' = 0 is out of range: allowed > 0"), std::string::npos)
            << args[1] << ": " << r.err;
    }
    r = collapse({"closures", "table", "--quantity", "cr"});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_NE(r.err.find("use --vary rep"), std::string::npos);
}

TEST(Cli, TimestepCampaignRefusesBadStepsBeforeWritingAnything) {
    const std::string out = ::testing::TempDir() + "/gc-timestep-refused";
    std::filesystem::remove_all(out);
    const auto same = collapse({"campaign", "timestep", "--out", out, "--packing", "loose", "--steps",
                                "0.001", "0.001", "0.0005"});
    EXPECT_EQ(same.code, kInvalid);
    EXPECT_NE(same.err.find("--steps: every step must be different"), std::string::npos) << same.err;
    const auto zero = collapse({"campaign", "timestep", "--out", out, "--packing", "loose", "--steps",
                                    "0.001", "0"});
    EXPECT_EQ(zero.code, kInvalid);
    EXPECT_NE(zero.err.find("--steps 0: a step must be > 0"), std::string::npos) << zero.err;
    const auto time = collapse({"campaign", "timestep", "--out", out, "--packing", "dense", "--steps",
                                "0.001", "0.0005", "--time", "0"});
    EXPECT_EQ(time.code, kInvalid);
    EXPECT_NE(time.err.find("--time 0: must be > 0"), std::string::npos) << time.err;
    const auto replicates = collapse({"campaign", "timestep", "--out", out, "--packing", "loose", "--steps",
                                      "0.001", "0.0005", "0.00025", "--replicates", "-1"});
    EXPECT_EQ(replicates.code, kInvalid);
    EXPECT_NE(replicates.err.find("--replicates -1: must be 0 or more"), std::string::npos) << replicates.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, GridCampaignRefusesAGridThatCutsTheColumnBeforeWritingAnything) {
    const std::string out = ::testing::TempDir() + "/gc-grid-refused";
    std::filesystem::remove_all(out);
    const auto r = collapse({"campaign", "grid", "--out", out, "--packing", "dense", "--cell-sizes",
                             "0.002", "0.004", "0.005"});
    EXPECT_EQ(r.code, kInvalid) << r.err;
    EXPECT_NE(r.err.find("mesh.cell_size = 0.004 does not tile the column"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "the 2 mm case was written before the check";
    const auto same = collapse({"campaign", "grid", "--out", out, "--packing", "dense", "--cell-sizes",
                                "0.002", "0.002", "0.001"});
    EXPECT_EQ(same.code, kInvalid);
    EXPECT_NE(same.err.find("--cell-sizes: every grid must be different"), std::string::npos) << same.err;
    const auto packing = collapse({"campaign", "grid", "--out", out, "--packing", "medium", "--cell-sizes",
                                   "0.002", "0.001"});
    EXPECT_EQ(packing.code, kInvalid);
    EXPECT_NE(packing.err.find("--packing 'medium': valid packings are loose, dense"), std::string::npos)
        << packing.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, HelpListsCommandsAndOptions) {
    auto r = collapse({"--help"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("closures"), std::string::npos);
    r = collapse({"closures", "taup", "--help"});
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("--model"), std::string::npos);
}

TEST(Cli, PlotWritesThePaperFigures) {
    if (!gc::programAvailable("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
    const auto dir = std::filesystem::path(::testing::TempDir()) / "gc-closure-figures";
    std::filesystem::remove_all(dir);
    const auto r = collapse({"closures", "plot", "--out-dir", dir.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* name : {"fig1a_taup_vs_c", "fig1b_taup_vs_rep", "figC1_cr_vs_rep"}) {
        std::ifstream png(dir / (std::string(name) + ".png"), std::ios::binary);
        char magic[4] = {};
        png.read(magic, 4);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG") << name;
        EXPECT_TRUE(std::filesystem::exists(dir / (std::string(name) + ".gp")));
        EXPECT_TRUE(std::filesystem::exists(dir / (std::string(name) + ".csv")));
    }
}

TEST(Cli, PlotWithoutGnuplotFailsClearly) {
    ::setenv("GC_GNUPLOT", "/nonexistent/gnuplot", 1);
    const auto r = collapse({"closures", "plot", "--out-dir", ::testing::TempDir() + "/gc-nogp"});
    ::unsetenv("GC_GNUPLOT");
    EXPECT_EQ(r.code, static_cast<int>(gc::ExitCode::Failure));
    EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r.err;
}

TEST(Cli, SpecListsEveryKeyAndTheDocsPageIsItsMarkdown) {
    const auto text = collapse({"spec"});
    EXPECT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("regularisation.nu_max"), std::string::npos) << text.out;
    const auto markdown = collapse({"spec", "--markdown"});
    EXPECT_EQ(markdown.code, 0) << markdown.err;
    const std::string onDisk = readText(std::filesystem::path(GC_SOURCE_DIR) / "docs" / "spec-keys.md");
    EXPECT_EQ(markdown.out, onDisk) << "docs/spec-keys.md is stale: collapse spec --markdown > docs/spec-keys.md";
}

TEST(Cli, ARenamedSpecKeyIsRefusedWithItsNewName) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "gc-cli-renamed";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "old.ini") << "[regularisation]\nnuMax = 1\n";
    const auto r = collapse({"generate", (dir / "old.ini").string(), "--out", (dir / "case").string()});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_NE(r.err.find("key 'regularisation.nuMax' is now 'regularisation.nu_max'"), std::string::npos) << r.err;
}


TEST(Cli, AnArgumentFileStandsForTheArgumentsWrittenInIt) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "gc-cli-argfile";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "study.args") << "# a study's settings\n\n--set regularisation.packing_compression=4\n"
                                      << "   --set regularisation.packing_compression_cells=1 --set time.end=3\n";
    const auto fromFile = generatedSpec(dir, "case3-dense.ini", {"@" + (dir / "study.args").string()});
    ASSERT_FALSE(fromFile.empty());
    EXPECT_NE(fromFile.find("regularisation.packing_compression = 4\n"), std::string::npos) << fromFile;
    EXPECT_NE(fromFile.find("time.end = 3\n"), std::string::npos) << fromFile;
    EXPECT_EQ(fromFile, generatedSpec(dir, "case3-dense.ini", {"--set", "regularisation.packing_compression=4", "--set",
                                            "regularisation.packing_compression_cells=1", "--set", "time.end=3"}));
}

TEST(Cli, AnArgumentFileThatCannotBeReadOrNamesAnotherIsRefusedByName) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "gc-cli-argfile-bad";
    std::filesystem::create_directories(dir);
    auto r = collapse({"spec", "@" + (dir / "missing.args").string()});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_NE(r.err.find("argument file '" + (dir / "missing.args").string() + "' cannot be read"),
              std::string::npos)
        << r.err;
    std::ofstream(dir / "outer.args") << "--set time.end=3\n@inner.args\n";
    r = collapse({"spec", "@" + (dir / "outer.args").string()});
    EXPECT_EQ(r.code, kInvalid);
    EXPECT_NE(r.err.find("outer.args', line 2: '@inner.args' names another argument file"), std::string::npos)
        << r.err;
}

TEST(Cli, TheShippedSettingsFilesAreValidOptionsOfEveryCase) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "gc-cli-shipped-args";
    std::filesystem::create_directories(dir);
    const auto options = std::filesystem::path(GC_SOURCE_DIR) / "cases" / "options";
    for (const auto& file : std::filesystem::directory_iterator(options)) {
        for (const auto* spec : {"case2-loose.ini", "case3-dense.ini"}) {
            EXPECT_FALSE(generatedSpec(dir, spec, {"@" + file.path().string()}).empty()) << file.path() << ", " << spec;
        }
    }
}
