// Sensitivity plans read from the paper's Tables 3 and 4.
#include "common/Errors.hpp"
#include "spec/CaseSpec.hpp"
#include "studies/Sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace {
const fs::path kSource = GC_SOURCE_DIR;
}

TEST(Sensitivity, Table3BecomesRunnableOverrides) {
    const auto paper = gc::loadPaperValues(kSource / "reference-data/lee-huang-paper.csv");
    std::vector<std::string> skipped;
    const auto plan = gc::sensitivityPlan(paper, "loose", skipped);
    // 13 parameters in Table 3, two values each (tau_p: three)
    EXPECT_EQ(plan.size(), 27u);
    EXPECT_TRUE(skipped.empty());
    const auto none = std::find_if(plan.begin(), plan.end(), [](const auto& v) { return v.name == "1/sigma_c=0"; });
    ASSERT_NE(none, plan.end());
    EXPECT_EQ(none->overrides, std::vector<std::string>{"sigma_c=1e+30"});
    const auto rz = std::find_if(plan.begin(), plan.end(), [](const auto& v) { return v.name == "tau_p=rz"; });
    ASSERT_NE(rz, plan.end());
    EXPECT_EQ(rz->overrides, std::vector<std::string>{"tau_p.model=rz"});
    // Every variant is a valid spec once applied to the loose case.
    for (const auto& v : plan) {
        EXPECT_NO_THROW(gc::readCaseSpec(kSource / "cases/case2-loose.ini", v.overrides)) << v.name;
    }
}

TEST(Sensitivity, Table4LeavesOutTheUnstatedValues) {
    const auto paper = gc::loadPaperValues(kSource / "reference-data/lee-huang-paper.csv");
    std::vector<std::string> skipped;
    const auto plan = gc::sensitivityPlan(paper, "dense", skipped);
    // K and chi rows give three values without the parameter values
    EXPECT_EQ(std::count_if(skipped.begin(), skipped.end(),
                            [](const auto& s) { return s.find("three values") != std::string::npos; }),
              6);
    EXPECT_EQ(gc::variantSlug("tau_p=rz"), "tau_p_rz");
    EXPECT_EQ(gc::variantSlug("c_i=0.554"), "c_i_0.554");
}

TEST(Sensitivity, OnlyTheRequestedRows) {
    const auto paper = gc::loadPaperValues(kSource / "reference-data/lee-huang-paper.csv");
    std::vector<std::string> skipped;
    const auto plan = gc::sensitivityPlan(paper, "loose", skipped);
    const auto taup = gc::keepParameters(plan, {"tau_p"});
    ASSERT_EQ(taup.size(), 3u);  // rz, engelund, new
    for (const auto& v : taup) EXPECT_EQ(v.parameter, "tau_p");
    EXPECT_EQ(gc::keepParameters(plan, {}).size(), plan.size());
    try {
        gc::keepParameters(plan, {"tau_q"});
        FAIL() << "no error for an unknown parameter";
    } catch (const gc::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'tau_q' is not varied in this table: allowed"), std::string::npos)
            << e.what();
    }
}
