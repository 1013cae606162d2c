// The graded mesh: fine cells where the grains go, cells growing by 10 % a
// cell beyond, and blockMesh's grading written for it.
#include "casegen/CaseWriter.hpp"
#include "common/Errors.hpp"
#include "spec/CaseSpec.hpp"
#include "spec/MeshLine.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

namespace fs = std::filesystem;

namespace {

const fs::path kCases = fs::path(GC_SOURCE_DIR) / "cases";

// The cell sizes of a line, from its centres: each centre is its cell's
// left edge plus half the cell
std::vector<double> sizesOf(const gc::MeshLine& line) {
    std::vector<double> sizes;
    double edge = 0;
    for (double c : line.centres()) {
        sizes.push_back(2 * (c - edge));
        edge += sizes.back();
    }
    return sizes;
}

}  // namespace

TEST(MeshLine, UniformWithoutAFinePartOrACoarserCell) {
    for (const auto& line : {gc::meshLine(0.3, 0, 0.001, 0.004), gc::meshLine(0.3, 0.3, 0.001, 0.004),
                             gc::meshLine(0.3, 0.18, 0.001, 0)}) {
        ASSERT_EQ(line.sections.size(), 1u);
        EXPECT_EQ(line.cells(), 300);
        EXPECT_EQ(line.grading(), "1");
        EXPECT_NEAR(line.centres()[299], 0.2995, 1e-12);
    }
}

TEST(MeshLine, FineCellsThenGrowthByATenthThenCoarseCellsToTheWall) {
    const auto line = gc::meshLine(0.3, 0.18, 0.001, 0.004);
    const auto sizes = sizesOf(line);
    ASSERT_EQ(static_cast<int>(sizes.size()), line.cells());
    // 180 cells of 1 mm to x = 0.18 m
    for (int i = 0; i < 180; ++i) ASSERT_NEAR(sizes[i], 0.001, 1e-12) << i;
    EXPECT_NEAR(std::accumulate(sizes.begin(), sizes.begin() + 180, 0.0), 0.18, 1e-12);
    // Then each cell 1.1 times the one before while below 4 mm: 1.1^14 = 3.80
    std::size_t i = 180;
    for (double expected = 0.0011; expected < 0.004; expected *= 1.1, ++i) {
        ASSERT_NEAR(sizes[i], expected, 1e-12) << i;
    }
    EXPECT_EQ(i, 194u);
    // Then cells of at most 4 mm, all alike, to the far wall
    for (; i < sizes.size(); ++i) {
        EXPECT_LE(sizes[i], 0.004 + 1e-12);
        EXPECT_GT(sizes[i], 0.0038);
        EXPECT_NEAR(sizes[i], sizes.back(), 1e-12);
    }
    EXPECT_NEAR(std::accumulate(sizes.begin(), sizes.end(), 0.0), 0.3, 1e-12);
    EXPECT_EQ(line.cells(), 180 + 14 + 23);
    EXPECT_EQ(line.grading(), "( (0.18 180 1) (0.03077248169 14 3.452271214) (0.08922751831 23 1) )");
}

TEST(MeshLine, ARemainderTooShortForACoarseCellStretchesTheGrowth) {
    // 5 cm beyond the fine part: growth to 4 mm takes 3.5 cm, leaves 1.5 cm
    const auto roomy = gc::meshLine(0.11, 0.06, 0.001, 0.004);
    EXPECT_EQ(roomy.sections.size(), 3u);
    // 3 mm beyond it: two grown cells (1.1, 1.21 mm) and 0.69 mm left, over
    // half the last, so a cell of its own; 2.5 mm: 0.19 mm left, absorbed
    const auto tight = gc::meshLine(0.063, 0.06, 0.001, 0.004);
    ASSERT_EQ(tight.sections.size(), 3u);
    EXPECT_EQ(tight.cells(), 63);
    const auto absorbed = gc::meshLine(0.0625, 0.06, 0.001, 0.004);
    ASSERT_EQ(absorbed.sections.size(), 2u);
    EXPECT_EQ(absorbed.cells(), 62);
    EXPECT_NEAR(absorbed.sections.back().length, 0.0025, 1e-15);
    const auto sizes = sizesOf(absorbed);
    EXPECT_NEAR(sizes[61] / sizes[60], 1.1, 1e-9);
    EXPECT_NEAR(std::accumulate(sizes.begin(), sizes.end(), 0.0), 0.0625, 1e-12);
}

TEST(MeshLine, TheSpecGradesBothSidesAndWritesTheMultiGrading) {
    const auto spec = gc::readCaseSpec(
        kCases / "case3-dense.ini",
        {"mesh.cell_size=0.001", "mesh.fine_length=0.18", "mesh.fine_height=0.06", "mesh.coarse_cell_size=0.004"});
    EXPECT_EQ(spec.cellsX(), 217);
    EXPECT_EQ(spec.cellsY(), 60 + 14 + 3);
    EXPECT_EQ(spec.gridDescription(),
              "217 x 77 cells of 0.001 m over x < 0.18 m and y < 0.06 m, growing to 0.004 m beyond");
    const auto mesh = gc::caseFiles(spec).at("system/blockMeshDict");
    EXPECT_NE(mesh.find("(217 77 1) simpleGrading (( (0.18 180 1) (0.03077248169 14 3.452271214) "
                        "(0.08922751831 23 1) ) ( (0.06 60 1)"),
              std::string::npos)
        << mesh;
    // The column's cells are the uniform grid's: c_i in, nothing out
    const auto onsets = gc::preparedOnsets(gc::readCaseSpec(
        kCases / "case3-dense.ini", {"mesh.cell_size=0.001", "mesh.fine_length=0.18", "mesh.fine_height=0.06",
                                     "mesh.coarse_cell_size=0.004", "settled_contacts.active=1",
                                     "settled_contacts.dilation_strain=3"}));
    ASSERT_EQ(onsets.size(), 217u * 77u);
    EXPECT_GT(onsets[59], spec.model.c0);
    EXPECT_DOUBLE_EQ(onsets[60], spec.model.c0);
    EXPECT_GT(onsets[217 * 41], spec.model.c0);
    EXPECT_DOUBLE_EQ(onsets[217 * 42], spec.model.c0);
}

TEST(MeshLine, TheFinePartHoldsTheColumnInWholeCells) {
    const auto dense = kCases / "case3-dense.ini";
    const auto errorOf = [&](const std::string& set) -> std::string {
        try {
            gc::readCaseSpec(dense, {"mesh.cell_size=0.001", "mesh.coarse_cell_size=0.004", set});
        } catch (const gc::InputError& e) {
            return e.what();
        }
        return "(accepted)";
    };
    EXPECT_NE(errorOf("mesh.fine_length=0.05").find(
                  "mesh.fine_length = 0.05 is out of range: allowed 0 (the whole tank) or column_width <= value "
                  "<= tank_length"),
              std::string::npos)
        << errorOf("mesh.fine_length=0.05");
    EXPECT_NE(errorOf("mesh.fine_height=0.04").find("mesh.fine_height = 0.04 is out of range"), std::string::npos);
    EXPECT_NE(errorOf("mesh.fine_height=0.2").find("mesh.fine_height = 0.2 is out of range"), std::string::npos);
    EXPECT_EQ(errorOf("mesh.fine_length=0.3"), "(accepted)");
    EXPECT_NE(errorOf("mesh.coarse_cell_size=-1").find("mesh.coarse_cell_size = -1 is out of range: allowed >= 0"),
              std::string::npos);
    // A fine part between cells takes the cell it ends in: 1.5 mm (a grid
    // study's) keeps 5 cm as 34 cells, to 5.1 cm
    const auto between = gc::readCaseSpec(dense, {"mesh.cell_size=0.0015", "geometry.tank_height=0.102",
                                                  "mesh.fine_height=0.05", "mesh.coarse_cell_size=0.004"});
    EXPECT_EQ(between.meshY().sections.front().cells, 34);
    EXPECT_NEAR(between.meshY().sections.front().length, 0.051, 1e-15);
    EXPECT_NEAR(between.meshY().centres()[33], 0.05025, 1e-15);
    // A grid as coarse as the coarse cells (a grid study's coarsest) is uniform
    const auto coarse = gc::readCaseSpec(
        dense, {"mesh.cell_size=0.005", "mesh.fine_length=0.18", "mesh.fine_height=0.06", "mesh.coarse_cell_size=0.004"});
    EXPECT_EQ(coarse.cellsX(), 60);
    EXPECT_EQ(coarse.gridDescription(), "60 x 20 cells of 0.005 m");
}
