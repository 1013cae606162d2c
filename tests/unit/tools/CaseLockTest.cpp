// One driver per case directory and campaign folder: a second `collapse
// run` or campaign on a case that another process drives leaves it alone,
// says who holds it, and exits with status 75, before it writes anything.
#include "app/Collapse.hpp"
#include "common/Errors.hpp"
#include "run/CaseLock.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
    int code;
    std::string out;
    std::string err;
};

Result collapse(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    gc::cli::Context ctx{out, err};
    const int code = gc::cli::run(args, ctx);
    return {code, out.str(), err.str()};
}

// A directory that `collapse run` takes for a case (it has a controlDict).
fs::path fakeCase(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / ("gc-lock-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    std::ofstream(dir / "system/controlDict") << "endTime 1;\n";
    return dir;
}

const int kBusy = static_cast<int>(gc::ExitCode::Busy);

}  // namespace

TEST(CaseLock, IsHeldByOneAndNamesItsHolder) {
    const fs::path dir = fakeCase("held");
    {
        auto first = gc::CaseLock::tryTake(dir);
        ASSERT_TRUE(first.has_value());
        EXPECT_FALSE(gc::CaseLock::tryTake(dir).has_value());
        const std::string holder = gc::CaseLock::holder(dir);
        EXPECT_EQ(holder.rfind("pid " + std::to_string(::getpid()) + " on ", 0), 0u) << holder;
        EXPECT_NE(holder.find(" UTC"), std::string::npos) << holder;
    }
    EXPECT_TRUE(gc::CaseLock::tryTake(dir).has_value()) << "a released lock is taken again";
}

TEST(CaseLock, RunLeavesACaseThatAnotherDriverHoldsAlone) {
    const fs::path dir = fakeCase("run");
    const auto held = gc::CaseLock::tryTake(dir);
    ASSERT_TRUE(held.has_value());
    const auto r = collapse({"run", dir.string(), "--progress", "1"});
    EXPECT_EQ(r.code, kBusy) << r.out << r.err;
    EXPECT_NE(r.out.find("gc-lock-run: in use by pid " + std::to_string(::getpid())), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 in use by another process"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("1 of 1 runs are in use by another process"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "run-state")) << "the case was touched";
    EXPECT_FALSE(fs::exists(dir / "log.solver")) << "a solver was started";
}

TEST(CaseLock, ACampaignOnAFolderInUseStopsBeforeWritingAnything) {
    const fs::path out = fs::path(::testing::TempDir()) / "gc-lock-campaign";
    fs::remove_all(out);
    fs::create_directories(out);
    const auto held = gc::CaseLock::tryTake(out);
    ASSERT_TRUE(held.has_value());
    const auto r = collapse({"campaign", "grid", "--out", out.string(), "--packing", "loose",
                             "--cell-sizes", "0.012", "0.006", "0.004", "--set", "geometry.tank_height=0.108"});
    EXPECT_EQ(r.code, kBusy) << r.err;
    EXPECT_NE(r.err.find("is in use by pid " + std::to_string(::getpid())), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "runs"));
}
