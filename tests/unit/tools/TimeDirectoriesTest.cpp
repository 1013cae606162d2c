// Resume never reads a torn write: the latest written time of a case (and of
// each processor directory) is checked before a run resumes from it, and an
// incomplete one is set aside, renamed, with the time before it kept.
#include "run/TimeDirectories.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kField =
    "FoamFile { object c; }\ninternalField uniform 0;\n\n"
    "// ************************************************************************* //\n";

void write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

// A root (a case or a processor directory) with 0 and complete written times.
void writeTimes(const fs::path& root, const std::vector<std::string>& times) {
    for (const auto* name : {"c", "Us"}) write(root / "0" / name, kField);
    for (const auto& t : times) {
        for (const auto* name : {"c", "Us", "nus"}) write(root / t / name, kField);
        write(root / t / "uniform/time", kField);
    }
}

class TimeDirectories : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("gc-times-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(TimeDirectories, CompleteTimesAreLeftAlone) {
    writeTimes(dir_, {"0.1", "0.2"});
    EXPECT_TRUE(gc::setAsideTornTimes(dir_).empty());
    EXPECT_TRUE(fs::exists(dir_ / "0.2"));
}

TEST_F(TimeDirectories, AFieldCutShortSetsTheTimeAsideAndKeepsIt) {
    writeTimes(dir_, {"0.1", "0.2"});
    fs::resize_file(dir_ / "0.2/Us", kField.size() / 2);
    const auto lines = gc::setAsideTornTimes(dir_);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find("time 0.2 is incomplete"), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find("Us cut short"), std::string::npos) << lines[0];
    EXPECT_FALSE(fs::exists(dir_ / "0.2"));
    EXPECT_TRUE(fs::exists(dir_ / "0.2.torn/Us"));
    EXPECT_TRUE(fs::exists(dir_ / "0.1/Us"));
}

TEST_F(TimeDirectories, AFieldNotWrittenYetIsTornToo) {
    writeTimes(dir_, {"0.1", "0.2"});
    fs::remove(dir_ / "0.2/nus");  // the time before it has nus
    ASSERT_EQ(gc::setAsideTornTimes(dir_).size(), 1u);
    EXPECT_TRUE(fs::exists(dir_ / "0.2.torn"));
    EXPECT_FALSE(gc::isCompleteTime(dir_ / "0.2.torn", dir_ / "0.1"));
}

TEST_F(TimeDirectories, EveryTornTimeFromTheLatestDownIsSetAsideButNotZero) {
    writeTimes(dir_, {"0.1", "0.2"});
    fs::remove(dir_ / "0.1/uniform/time");
    fs::resize_file(dir_ / "0.2/c", 10);
    EXPECT_EQ(gc::setAsideTornTimes(dir_).size(), 2u);
    EXPECT_TRUE(fs::exists(dir_ / "0.1.torn"));
    EXPECT_TRUE(fs::exists(dir_ / "0/c"));
}

TEST_F(TimeDirectories, ASecondTornWriteOfTheSameTimeGetsAName) {
    writeTimes(dir_, {"0.1"});
    fs::create_directories(dir_ / "0.1.torn");
    fs::resize_file(dir_ / "0.1/c", 10);
    gc::setAsideTornTimes(dir_);
    EXPECT_TRUE(fs::exists(dir_ / "0.1.torn2/c"));
}

TEST_F(TimeDirectories, ATimeTornOnOneRankIsSetAsideOnEveryRank) {
    writeTimes(dir_ / "processor0", {"0.1", "0.2"});
    writeTimes(dir_ / "processor1", {"0.1", "0.2"});
    fs::resize_file(dir_ / "processor1/0.2/Us", 30);
    EXPECT_EQ(gc::setAsideTornTimes(dir_).size(), 2u);
    EXPECT_TRUE(fs::exists(dir_ / "processor0/0.2.torn"));
    EXPECT_TRUE(fs::exists(dir_ / "processor1/0.2.torn"));
    EXPECT_TRUE(fs::exists(dir_ / "processor0/0.1"));
}

TEST_F(TimeDirectories, ATimeWrittenOnOneRankOnlyIsSetAside) {
    writeTimes(dir_ / "processor0", {"0.1", "0.2"});
    writeTimes(dir_ / "processor1", {"0.1"});
    ASSERT_EQ(gc::setAsideTornTimes(dir_).size(), 1u);
    EXPECT_TRUE(fs::exists(dir_ / "processor0/0.2.torn"));
}

TEST_F(TimeDirectories, ARunResumesFromItsLatestTimeWhereverItLies) {
    // Decomposed on 2 ranks and gathered up to 0.2 s
    writeTimes(dir_, {"0.1", "0.2"});
    writeTimes(dir_ / "processor0", {"0.1", "0.2"});
    writeTimes(dir_ / "processor1", {"0.1", "0.2"});
    EXPECT_FALSE(gc::newestInProcessors(dir_));
    EXPECT_FALSE(gc::needsDecomposition(dir_, 2));
    EXPECT_TRUE(gc::needsDecomposition(dir_, 3)) << "no processor2";

    // The ranks went on to 0.3 s, not gathered: resumed on 2 ranks as it is,
    // on other counts (or serially) after gathering
    writeTimes(dir_ / "processor0", {"0.3"});
    writeTimes(dir_ / "processor1", {"0.3"});
    EXPECT_TRUE(gc::newestInProcessors(dir_));
    EXPECT_FALSE(gc::needsDecomposition(dir_, 2));

    // A serial run went on to 0.4 s in the case directory: decomposed again
    writeTimes(dir_, {"0.3", "0.4"});
    EXPECT_FALSE(gc::newestInProcessors(dir_));
    EXPECT_TRUE(gc::needsDecomposition(dir_, 2));

    // Never decomposed
    fs::remove_all(dir_ / "processor0");
    fs::remove_all(dir_ / "processor1");
    EXPECT_FALSE(gc::newestInProcessors(dir_));
    EXPECT_TRUE(gc::needsDecomposition(dir_, 2));
}

}  // namespace
