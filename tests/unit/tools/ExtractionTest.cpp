// `collapse extract`: the HDF5 file of a run, read back.
#include "SyntheticRun.hpp"
#include "common/Errors.hpp"
#include "common/Process.hpp"
#include "results/Extraction.hpp"
#include "results/Hdf5File.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

TEST(Extraction, RoundTripThroughHdf5) {
    const fs::path run = gc::test::syntheticRun("extract");
    const fs::path file = run / "results.h5";
    gc::extractRun(run, file);
    EXPECT_FALSE(fs::exists(file.string() + ".tmp"));

    const gc::Hdf5File h5(file, gc::Hdf5File::Mode::Read);
    EXPECT_EQ(h5.readVector("/diagnostics/time"), (std::vector<double>{0.01, 0.66}));
    EXPECT_EQ(h5.readVector("/diagnostics/L(c=0.5)"), (std::vector<double>{0.06, 0.10}));
    EXPECT_EQ(h5.readVector("/profiles/c0.5/time"), (std::vector<double>{0.01, 0.66}));
    EXPECT_EQ(h5.readVector("/profiles/c0.5/x"), (std::vector<double>{0.0, 0.1}));
    EXPECT_EQ(h5.readVector("/profiles/c0.5/h"), (std::vector<double>{0.048, 0.0, 0.03, 0.01}));
    EXPECT_DOUBLE_EQ(h5.readNumberAttribute("/parameters", "model.K"), 1e8);
    EXPECT_EQ(h5.readStringAttribute("/parameters", "case.name"), "synthetic");
    EXPECT_EQ(h5.readStringAttribute("/", "openfoam_build"), "OPENFOAM=1912");
    EXPECT_DOUBLE_EQ(h5.readNumberAttribute("/", "time_steps"), 2);
    EXPECT_FALSE(h5.readStringAttribute("/", "git_revision").empty());
    EXPECT_EQ(h5.readStringAttribute("/diagnostics/time", "units"), "s");
    EXPECT_EQ(h5.readStringAttribute("/diagnostics/L(c=0.5)", "units"), "m");
    EXPECT_EQ(h5.readStringAttribute("/diagnostics/pd_bed(x=0.02)", "units"), "Pa");
    EXPECT_EQ(h5.readStringAttribute("/diagnostics/c_max", "units"), "1");
    EXPECT_EQ(h5.readStringAttribute("/diagnostics/solid_mass", "units"), "kg/m");
    EXPECT_EQ(h5.readStringAttribute("/profiles/c0.5/h", "units"), "m");
}

TEST(Extraction, H5dumpReadsTheFile) {
    if (!gc::programAvailable("h5dump")) GTEST_SKIP() << "h5dump not installed (Debian hdf5-tools)";
    const fs::path run = gc::test::syntheticRun("h5dump");
    gc::extractRun(run, run / "results.h5");
    EXPECT_EQ(gc::runProcess({"h5dump", "-H", "results.h5"}, run, run / "h5dump.log").exitCode, 0);
}

TEST(Extraction, AFailedWriteKeepsThePreviousFile) {
    const fs::path run = gc::test::syntheticRun("extract-full");
    const fs::path file = run / "results.h5";
    gc::extractRun(run, file);
    const auto before = fs::file_size(file);
    fs::create_symlink("/dev/full", file.string() + ".tmp");  // a full disk under the new file
    try {
        gc::extractRun(run, file);
        ADD_FAILURE() << "a write to a full disk succeeded";
    } catch (const gc::Failure& e) {
        EXPECT_NE(std::string(e.what()).find("cannot write " + file.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("the previous file is kept"), std::string::npos) << e.what();
    }
    EXPECT_EQ(fs::file_size(file), before);
    EXPECT_FALSE(fs::exists(fs::symlink_status(file.string() + ".tmp")));
    const gc::Hdf5File h5(file, gc::Hdf5File::Mode::Read);
    EXPECT_EQ(h5.readVector("/diagnostics/time"), (std::vector<double>{0.01, 0.66}));
}
