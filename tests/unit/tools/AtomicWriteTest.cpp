// Every file the tools write goes through writeFileAtomically: a write that
// fails says which file and why, and leaves the previous file whole.
#include "common/Errors.hpp"
#include "common/Table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

class AtomicWrite : public ::testing::Test {
protected:
    void SetUp() override {
        // One folder per test: ctest runs them in parallel.
        dir_ = fs::temp_directory_path() /
               ("gc-atomic-write-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string messageOf(const fs::path& p, const std::string& text) {
        try {
            gc::writeFileAtomically(p, text);
        } catch (const gc::Failure& e) {
            return e.what();
        }
        return "";
    }
    fs::path dir_;
};

}  // namespace

TEST_F(AtomicWrite, ReplacesTheFileWhole) {
    const fs::path file = dir_ / "run-state";
    gc::writeFileAtomically(file, "status=running\n");
    gc::writeFileAtomically(file, "status=done\n");
    EXPECT_EQ(gc::readTextFile(file), "status=done\n");
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
}

TEST_F(AtomicWrite, AFullDiskKeepsThePreviousFile) {
    const fs::path file = dir_ / "report.md";
    gc::writeFileAtomically(file, "the complete report\n");
    // The temporary file lands on /dev/full: every write fails with ENOSPC.
    fs::create_symlink("/dev/full", file.string() + ".tmp");
    const std::string message = messageOf(file, std::string(1 << 16, 'x'));
    EXPECT_NE(message.find("cannot write " + file.string() + ": No space left on device"), std::string::npos)
        << message;
    EXPECT_NE(message.find("the previous file is kept"), std::string::npos) << message;
    EXPECT_EQ(gc::readTextFile(file), "the complete report\n");
    EXPECT_FALSE(fs::exists(fs::symlink_status(file.string() + ".tmp")));
}

TEST_F(AtomicWrite, AMissingFolderIsNamed) {
    const fs::path file = dir_ / "no-such-folder" / "validation.txt";
    const std::string message = messageOf(file, "x");
    EXPECT_NE(message.find("cannot write " + file.string() + ": No such file or directory"), std::string::npos)
        << message;
    EXPECT_EQ(message.find("previous"), std::string::npos) << message;
}

TEST_F(AtomicWrite, AFailedRenameSaysWhy) {
    const fs::path target = dir_ / "report";  // a folder where the file should go
    fs::create_directories(target / "figures");
    const std::string message = messageOf(target, "x");
    EXPECT_NE(message.find("cannot write " + target.string() + ": Is a directory"), std::string::npos) << message;
    EXPECT_FALSE(fs::exists(target.string() + ".tmp"));
    EXPECT_TRUE(fs::is_directory(target / "figures"));
}
