// Progress that people read at a glance: on a terminal one line per running
// case, redrawn in place with a bar; in a file or CI's log plain lines only.
#include "run/ProgressBoard.hpp"
#include "run/Engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string kErase = "\x1b[1A\x1b[2K";

class ProgressBoardTest : public ::testing::Test {
protected:
    void SetUp() override {
        // One folder per test: ctest runs them in parallel.
        run_ = fs::temp_directory_path() /
               ("gc-progress-board-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())) /
               "caseA";
        fs::remove_all(run_.parent_path());
        fs::create_directories(run_ / "system");
        std::ofstream(run_ / "system/controlDict") << "FoamFile {}\nendTime         2;\n";
        std::ofstream(run_ / "log.solver") << "\nTime = 0.5\n\ndeltaT = 0.001\nExecutionTime = 3 s  ETA = 30 s\n";
    }
    void TearDown() override { fs::remove_all(run_.parent_path()); }
    fs::path run_;
};

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

}  // namespace

TEST(ProgressBar, FillsItsShareOfTheWidth) {
    EXPECT_EQ(gc::progressBar(0.45), "[#########...........]  45 %");
    EXPECT_EQ(gc::progressBar(0.0, 4), "[....]   0 %");
    EXPECT_EQ(gc::progressBar(1.7, 4), "[####] 100 %");
    EXPECT_EQ(gc::progressBar(std::nan(""), 4), "[....]   0 %");  // end time not written yet
}

TEST_F(ProgressBoardTest, AStepWhoseLogOutgrowsTheTailStillShowsItsTime) {
    std::ofstream log(run_ / "log.solver");
    log << "\ndeltaT = 0.001\nTime = 0.75\n\n";
    for (int i = 0; i < 400; ++i) log << "GAMG:  Solving for p_rgh, Initial residual = 0.01, No Iterations 4\n";
    log << "ExecutionTime = 9 s  ClockTime = 9 s  ETA = 15 s\n";
    log.close();
    EXPECT_EQ(gc::progressLine(run_), "t = 0.75 / 2 s, deltaT = 0.001 s, ETA 15 s");
}

TEST_F(ProgressBoardTest, PlainLinesInAFile) {
    std::ostringstream out;
    EXPECT_FALSE(gc::ProgressBoard::liveFor(out));
    gc::ProgressBoard board(out, false);
    board.say("caseA: starting");
    board.show({{"caseA", run_.string()}});
    board.show({{"caseA", run_.string()}});
    board.show({});
    EXPECT_EQ(out.str(),
              "[collapse run] caseA: starting\n"
              "[collapse run] caseA: t = 0.5 / 2 s, deltaT = 0.001 s, ETA 30 s\n"
              "[collapse run] caseA: t = 0.5 / 2 s, deltaT = 0.001 s, ETA 30 s\n");
}

TEST_F(ProgressBoardTest, OneLinePerRunRedrawnInPlaceOnATerminal) {
    std::ostringstream out;
    gc::ProgressBoard board(out, true);
    board.show({{"caseA", run_.string()}});
    const std::string row = "[collapse run] caseA [#####...............]  25 %  t = 0.5 / 2 s, "
                            "deltaT = 0.001 s, ETA 30 s\n";
    EXPECT_EQ(out.str(), row);
    board.show({{"caseA", run_.string()}});  // the row is erased, then drawn again
    EXPECT_EQ(out.str(), row + kErase + row);
    board.say("caseB: done in 12 s");  // a lasting line goes above the board
    const std::string drawn = row + kErase + row + kErase + "[collapse run] caseB: done in 12 s\n" + row;
    EXPECT_EQ(out.str(), drawn);
    board.say("caseA: done in 14 s");  // a case that ended leaves the board
    EXPECT_EQ(out.str(), drawn + kErase + "[collapse run] caseA: done in 14 s\n");
    board.show({});  // nothing is drawn, so nothing is erased
    EXPECT_EQ(count(out.str(), kErase), 3u);
}
