// Loading the digitized Rondon et al. (2011) data through the manifest, and
// the errors for a missing directory, file, unit or malformed line.
#include "common/Errors.hpp"
#include "validation/Experiments.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace {

const fs::path kManifest = fs::path(GC_SOURCE_DIR) / "reference-data" / "rondon2011.ini";
const fs::path kData = GC_REFERENCE_DATA_DIR;

const gc::MeasuredSeries& byName(const std::vector<gc::MeasuredSeries>& all, const std::string& n) {
    for (const auto& s : all) {
        if (s.name == n) return s;
    }
    throw std::runtime_error("no series " + n);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("gc-refdata-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

class RondonData : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::is_directory(kData)) {
            GTEST_SKIP() << "reference data not found at " << kData
                         << " (configure with -DGC_REFERENCE_DATA_DIR=...)";
        }
    }
};

TEST_F(RondonData, EverySeriesOfTheManifestLoadsInSIUnits) {
    const auto all = gc::loadExperiments(kData, kManifest);
    ASSERT_EQ(all.size(), 9u);
    const auto& front = byName(all, "loose.front");
    EXPECT_EQ(front.kind, gc::MeasuredSeries::Kind::Front);
    EXPECT_DOUBLE_EQ(front.points.front().x, 0.085);    // s
    EXPECT_DOUBLE_EQ(front.points.front().y, 0.06921);  // 6.921 cm
    EXPECT_EQ(front.points.size(), 10u);
    const auto& loose066 = byName(all, "loose.profile.0.66");
    EXPECT_DOUBLE_EQ(loose066.time, 0.66);
    EXPECT_DOUBLE_EQ(loose066.points.front().x, 0.001658);
    EXPECT_DOUBLE_EQ(loose066.points.front().y, 0.039896);
}

TEST_F(RondonData, TheCentimetreProfileIsConvertedAndFlagged) {
    const auto all = gc::loadExperiments(kData, kManifest);
    const auto& dense9 = byName(all, "dense.profile.9");
    EXPECT_TRUE(dense9.suspect);
    EXPECT_NEAR(dense9.points.front().y, 0.04215436515172643, 1e-15);  // 4.2154... cm
    // Its heights are like the other dense profiles' (about H_i = 4.2 cm).
    const auto& dense12 = byName(all, "dense.profile.12");
    EXPECT_NEAR(dense9.points.front().y, dense12.points.front().y, 0.005);
    EXPECT_FALSE(dense12.suspect);
}

TEST(Experiments, MissingDirectoryIsAnInputErrorThatSaysWhatToGive) {
    try {
        gc::loadExperiments("/nonexistent/rondon", kManifest);
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'/nonexistent/rondon' does not exist"),
                  std::string::npos);
        EXPECT_NE(std::string(e.what()).find("Rondon"), std::string::npos);
    }
}

TEST(Experiments, MalformedLineNamesFileAndLine) {
    const auto dir = scratch("bad-line");
    writeText(dir / "f.csv", "X\tY\n0.1\t0.2\n0.3 abc\n");
    try {
        gc::readTwoColumnFile(dir / "f.csv");
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("f.csv:3: expected two numbers"), std::string::npos)
            << e.what();
    }
}

TEST(Experiments, AcceptsCommaAndTabSeparatorsAndCRLF) {
    const auto dir = scratch("separators");
    writeText(dir / "f.csv", "X,Y\r\n1,2\r\n3\t4\r\n\r\n");
    const auto points = gc::readTwoColumnFile(dir / "f.csv");
    ASSERT_EQ(points.size(), 2u);
    EXPECT_DOUBLE_EQ(points[1].y, 4.0);
}

TEST(Experiments, ManifestErrorsNameSectionAndKey) {
    const auto dir = scratch("manifest");
    writeText(dir / "data", "t x\n0 1\n");
    writeText(dir / "m.ini", "[a]\nfile = data\nkind = front\npacking = loose\nlength_unit = ft\n");
    try {
        gc::loadExperiments(dir, dir / "m.ini");
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("[a] length_unit = 'ft': valid units are m, cm, mm"),
                  std::string::npos)
            << e.what();
    }
    writeText(dir / "m.ini", "[b]\nkind = front\npacking = loose\nlength_unit = m\n");
    try {
        gc::loadExperiments(dir, dir / "m.ini");
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("[b] needs 'file'"), std::string::npos) << e.what();
    }
    writeText(dir / "m.ini",
              "[c]\nfile = data\nkind = profile\npacking = loose\nlength_unit = m\ntime = 2s\n");
    try {
        gc::loadExperiments(dir, dir / "m.ini");
        FAIL();
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("[c] time = '2s' is not a number"), std::string::npos)
            << e.what();
    }
}
