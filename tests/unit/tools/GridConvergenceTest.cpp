// Grid-convergence estimates against series of known order, and the check
// that every grid of a study starts from the same column.
#include "common/Errors.hpp"
#include "spec/CaseSpec.hpp"
#include "studies/GridConvergence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace {
const fs::path kSource = GC_SOURCE_DIR;

std::vector<double> series(const std::vector<double>& h, double phi0, double c, double p) {
    std::vector<double> phi;
    for (double x : h) phi.push_back(phi0 + c * std::pow(x, p));
    return phi;
}
}  // namespace

TEST(GridConvergence, ASlowSeriesIsNotInItsAsymptoticRange) {
    const std::vector<double> h{1, 2, 4};
    const auto slow = gc::gridEstimate(h, series(h, 10, 3, 0.3));
    EXPECT_EQ(slow.convergence, gc::Convergence::Monotone);
    EXPECT_NEAR(slow.order, 0.3, 1e-6);
    EXPECT_FALSE(gc::inAsymptoticRange(slow));
    EXPECT_TRUE(gc::inAsymptoticRange(gc::gridEstimate(h, series(h, 10, 3, 1))));
    EXPECT_FALSE(gc::inAsymptoticRange(gc::gridEstimate(h, {13, 11, 14})));  // oscillatory
}

TEST(GridConvergence, ReplicateSpreadLeavesUnfinishedRunsOut) {
    const double nan = std::nan("");
    EXPECT_NEAR(gc::replicateSpread({11.43, 11.49, nan, 11.39}), 0.10, 1e-12);
    EXPECT_TRUE(std::isnan(gc::replicateSpread({11.43, nan})));
    EXPECT_TRUE(std::isnan(gc::replicateSpread({})));
}

TEST(GridConvergence, SecondOrderOnHalvedGrids) {
    // phi = 10 + 3 h^2 on h = 1, 2, 4: 13, 22, 58
    const auto e = gc::gridEstimate({1, 2, 4}, {13, 22, 58});
    EXPECT_EQ(e.convergence, gc::Convergence::Monotone);
    EXPECT_NEAR(e.order, 2.0, 1e-9);
    EXPECT_NEAR(e.extrapolated, 10.0, 1e-9);
    // GCI = 1.25 |(13 - 22)/13| / (2^2 - 1)
    EXPECT_NEAR(e.gciFine, 1.25 * 9.0 / 13.0 / 3.0, 1e-9);
}

TEST(GridConvergence, UnequalRefinementRatiosRecoverTheOrder) {
    // The grids of the dense study, 1, 1.5 and 2 mm, with an order of 1.3
    const std::vector<double> h{0.002, 0.001, 0.0015};  // any order
    const auto e = gc::gridEstimate(h, series(h, 0.135, -40.0, 1.3));
    EXPECT_EQ(e.convergence, gc::Convergence::Monotone);
    EXPECT_NEAR(e.order, 1.3, 1e-8);
    EXPECT_NEAR(e.extrapolated, 0.135, 1e-10);
}

TEST(GridConvergence, OnlyTheThreeFinestGridsCount) {
    // A fourth, coarse grid far off the asymptotic range changes nothing
    const std::vector<double> h{0.001, 0.0015, 0.002};
    auto phi = series(h, 5.0, 100.0, 1.0);
    const auto three = gc::gridEstimate(h, phi);
    phi.push_back(-50);
    const auto four = gc::gridEstimate({0.001, 0.0015, 0.002, 0.01}, phi);
    EXPECT_DOUBLE_EQ(four.order, three.order);
    EXPECT_DOUBLE_EQ(four.extrapolated, three.extrapolated);
}

TEST(GridConvergence, ChangesOfAlternatingSignAreOscillatory) {
    const auto e = gc::gridEstimate({1, 2, 4}, {1.0, 2.0, 1.5});
    EXPECT_EQ(e.convergence, gc::Convergence::Oscillatory);
}

TEST(GridConvergence, ChangesGrowingWithRefinementDiverge) {
    // phi = 1/h: the finer the grid, the larger the change
    const auto e = gc::gridEstimate({1, 2, 4}, {1.0, 0.5, 0.25});
    EXPECT_EQ(e.convergence, gc::Convergence::Diverging);
    // With unequal ratios a shrinking change can still mean p < 0: 1, 1.5, 2
    // give eps32/eps21 = ln(4/3)/ln(1.5) = 0.71 at p -> 0
    const std::vector<double> h{1, 1.5, 2};
    EXPECT_EQ(gc::gridEstimate(h, series(h, 0, 1, -0.5)).convergence, gc::Convergence::Diverging);
    EXPECT_EQ(gc::gridEstimate(h, series(h, 0, 1, 0.2)).convergence, gc::Convergence::Monotone);
}

TEST(GridConvergence, EqualFinestValuesAreUnchanged) {
    const auto e = gc::gridEstimate({1, 2, 4}, {3.0, 3.0, 3.5});
    EXPECT_EQ(e.convergence, gc::Convergence::Unchanged);
    EXPECT_EQ(e.extrapolated, 3.0);
}

TEST(GridConvergence, NeedsThreeDifferentGrids) {
    EXPECT_THROW(gc::gridEstimate({1, 2}, {1, 2}), gc::InputError);
    EXPECT_THROW(gc::gridEstimate({1, 2, 2}, {1, 2, 3}), gc::InputError);
    EXPECT_THROW(gc::gridEstimate({1, 2, 3}, {1, 2}), gc::InputError);
}

TEST(GridConvergence, EveryGridMustTileTheColumn) {
    const fs::path spec = kSource / "cases/case3-dense.ini";
    // 1.5 mm tiles the 6 x 4.2 cm column; the tank needs a height it divides
    EXPECT_NO_THROW(gc::requireWholeColumn(
        gc::readCaseSpec(spec, {"mesh.cell_size=0.0015", "geometry.tank_height=0.102"}), "case3"));
    // 4 mm divides the tank but not the column's 4.2 cm
    try {
        gc::requireWholeColumn(gc::readCaseSpec(spec, {"mesh.cell_size=0.004"}), "case3-dense.ini");
        FAIL() << "a grid that cuts the column was accepted";
    } catch (const gc::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("case3-dense.ini: mesh.cell_size = 0.004 does not tile the column (0.06 x 0.042 m)"),
                  std::string::npos) << what;
        EXPECT_NE(what.find("geometry.column_height"), std::string::npos) << what;
    }
}
