// A figure is drawn under a temporary name and renamed when complete: a
// gnuplot that fails leaves the previous figure, and the script written
// beside it redraws the figure by hand.
#include "common/Errors.hpp"
#include "common/Gnuplot.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

class Gnuplot : public ::testing::Test {
protected:
    void SetUp() override {
        if (!gc::programAvailable("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
        dir_ = fs::temp_directory_path() /
               ("gc-gnuplot-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    static std::string script(const std::string& plot) { return gc::gnuplotPreamble("line", "a line") + plot; }
    bool onlyTheFigureAndItsScript() const {
        for (const auto& entry : fs::directory_iterator(dir_)) {
            const auto name = entry.path().filename().string();
            if (name != "line.png" && name != "line.gp") return false;
        }
        return true;
    }
    fs::path dir_;
};

}  // namespace

TEST_F(Gnuplot, DrawsTheFigureUnderItsOwnNameOnly) {
    gc::renderGnuplot(dir_, "line", script("plot x\n"));
    EXPECT_GT(fs::file_size(dir_ / "line.png"), 1000u);
    EXPECT_TRUE(onlyTheFigureAndItsScript());
}

TEST_F(Gnuplot, AFailedDrawingKeepsThePreviousFigure) {
    gc::renderGnuplot(dir_, "line", script("plot x\n"));
    const std::string before = gc::readTextFile(dir_ / "line.png");
    std::string message;
    try {
        gc::renderGnuplot(dir_, "line", script("plot x**2\nplot no_such_function(x)\n"));
    } catch (const gc::Failure& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("gnuplot failed on"), std::string::npos) << message;
    EXPECT_EQ(gc::readTextFile(dir_ / "line.png"), before);
    fs::remove(dir_ / "line.gnuplot.log");
    EXPECT_TRUE(onlyTheFigureAndItsScript());
}

TEST_F(Gnuplot, TheScriptRedrawsTheFigureByHand) {
    gc::renderGnuplot(dir_, "line", script("plot x\n"));
    fs::remove(dir_ / "line.png");
    const std::string command = "cd '" + dir_.string() + "' && gnuplot line.gp";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_GT(fs::file_size(dir_ / "line.png"), 1000u);
}
