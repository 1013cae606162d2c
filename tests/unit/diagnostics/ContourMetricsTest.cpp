// H, L and h(x) of a contour from synthetic fields with known answers.
#include "diagnostics/ContourMetrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

namespace dg = gc::diagnostics;

namespace {

// Cell centres of a uniform nx x ny grid over [0, lx] x [0, ly].
std::vector<dg::CellSample> grid(int nx, int ny, double lx, double ly,
                                 const std::function<double(double, double)>& c) {
    std::vector<dg::CellSample> cells;
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            const double x = (i + 0.5) * lx / nx;
            const double y = (j + 0.5) * ly / ny;
            cells.push_back({x, y, c(x, y)});
        }
    }
    return cells;
}

}  // namespace

TEST(ContourMetrics, LinearFieldIsRecoveredExactly) {
    // c = 0.6 - 2 x - 4 y: linear along columns and rows, so the
    // interpolated contour c = 0.5 is exact: h(x) = (0.1 - 2 x) / 4 and the
    // bottom-row maximum crosses 0.5 at x = (0.1 - 4 y0) / 2.
    const double dx = 0.3 / 150, dy = 0.1 / 50;
    const auto cells = grid(150, 50, 0.3, 0.1, [](double x, double y) { return 0.6 - 2 * x - 4 * y; });
    const auto m = dg::contourMetrics(cells, 0.5, 0.1);
    const double x0 = 0.5 * dx, y0 = 0.5 * dy;
    EXPECT_NEAR(m.height, (0.1 - 2 * x0) / 4, 1e-12);
    EXPECT_NEAR(m.runout, (0.1 - 4 * y0) / 2, 1e-12);
    ASSERT_EQ(m.profile.size(), 150u);
    for (const auto& p : m.profile) {
        const double expected = std::max(0.0, (0.1 - 2 * p.x) / 4);
        // Columns whose bottom cell is already below the level have h = 0.
        if (0.6 - 2 * p.x - 4 * y0 >= 0.5) {
            EXPECT_NEAR(p.h, expected, 1e-12) << p.x;
        } else {
            EXPECT_EQ(p.h, 0.0) << p.x;
        }
    }
}

TEST(ContourMetrics, InitialColumnWithinHalfACell) {
    // The Case 2 column, 6 cm x 4.8 cm at c = 0.553, on a 2 mm grid.
    const double d = 0.002;
    const auto cells = grid(150, 50, 0.3, 0.1, [](double x, double y) {
        return x < 0.06 && y < 0.048 ? 0.553 : 0.0;
    });
    const auto m = dg::contourMetrics(cells, 0.5, 0.1);
    // Interpolating between the centres at 4.7 and 4.9 cm: 4.7 + 0.2 (0.053 / 0.553) cm
    EXPECT_NEAR(m.height, 0.047 + d * 0.053 / 0.553, 1e-12);
    EXPECT_NEAR(m.runout, 0.059 + d * 0.053 / 0.553, 1e-12);
    EXPECT_LT(std::abs(m.height - 0.048), d / 2);
    EXPECT_LT(std::abs(m.runout - 0.06), d / 2);
    // The c = 0.1 contour sits closer to the step than c = 0.5.
    const auto visible = dg::contourMetrics(cells, 0.1, 0.1);
    EXPECT_GT(visible.runout, m.runout);
    EXPECT_GT(visible.height, m.height);
}

TEST(ContourMetrics, OrderOfSamplesDoesNotMatter) {
    auto cells = grid(40, 20, 0.3, 0.1, [](double x, double y) { return 0.6 - x - 3 * y; });
    const auto sorted = dg::contourMetrics(cells, 0.5, 0.1);
    std::shuffle(cells.begin(), cells.end(), std::mt19937(42));
    const auto shuffled = dg::contourMetrics(cells, 0.5, 0.1);
    EXPECT_DOUBLE_EQ(sorted.height, shuffled.height);
    EXPECT_DOUBLE_EQ(sorted.runout, shuffled.runout);
    ASSERT_EQ(sorted.profile.size(), shuffled.profile.size());
}

TEST(ContourMetrics, FullColumnReachesTheTopAndTheFarWall) {
    const auto cells = grid(10, 5, 0.3, 0.1, [](double, double) { return 0.55; });
    const auto m = dg::contourMetrics(cells, 0.5, 0.1);
    EXPECT_DOUBLE_EQ(m.height, 0.1);
    EXPECT_DOUBLE_EQ(m.runout, 0.3 * 9.5 / 10);  // the last column centre
}

TEST(ContourMetrics, GrainsCarriedApartAreNotTheDeposit) {
    // The Case 2 column, and two packed cells against the far wall (a dry
    // run's dilute current settling in the corner of the closed tank), the
    // upper one taller than the column: H and L stay the column's, the
    // profile shows the patch.
    const auto cells = grid(150, 50, 0.3, 0.1, [](double x, double y) {
        const bool column = x < 0.06 && y < 0.048;
        const bool patch = x > 0.298 && y > 0.05 && y < 0.054;
        return column || patch ? 0.553 : 0.0;
    });
    const auto m = dg::contourMetrics(cells, 0.5, 0.1);
    EXPECT_NEAR(m.height, 0.047 + 0.002 * 0.053 / 0.553, 1e-12);
    EXPECT_NEAR(m.runout, 0.059 + 0.002 * 0.053 / 0.553, 1e-12);
    EXPECT_GT(m.profile.back().h, 0.05);
}

TEST(ContourMetrics, NoSolidGivesZero) {
    const auto m = dg::contourMetrics(grid(10, 5, 0.3, 0.1, [](double, double) { return 0.01; }),
                                      0.5, 0.1);
    EXPECT_EQ(m.height, 0.0);
    EXPECT_EQ(m.runout, 0.0);
    EXPECT_THROW(dg::contourMetrics({}, 0.5, 0.1), std::invalid_argument);
}

TEST(ProfileHeight, InterpolatesAndIsZeroOutside) {
    const std::vector<dg::ProfilePoint> p{{0.01, 0.04}, {0.03, 0.02}, {0.05, 0.0}};
    EXPECT_DOUBLE_EQ(dg::profileHeightAt(p, 0.02), 0.03);
    EXPECT_DOUBLE_EQ(dg::profileHeightAt(p, 0.01), 0.04);
    EXPECT_DOUBLE_EQ(dg::profileHeightAt(p, 0.005), 0.0);
    EXPECT_DOUBLE_EQ(dg::profileHeightAt(p, 0.2), 0.0);
}
