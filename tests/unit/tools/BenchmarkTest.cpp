// The benchmark's arithmetic and its reading of solver logs, on made-up
// logs with known answers (the runs themselves: bench_smoke_test.sh).
#include "common/Table.hpp"
#include "studies/Benchmark.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

TEST(Benchmark, StepsAndTimeStepsFromTheLog) {
    const fs::path log = fs::path(::testing::TempDir()) / "gc-bench-log";
    gc::writeFileAtomically(log,
                            "Starting time loop\n\ndeltaT = 0.001\nTime = 0.001\n\n"
                            "PIMPLE: iteration 1\ndeltaT = 0.0005\nTime = 0.0015\n"
                            "deltaT = 0.0005\nTime = 0.002\nExecutionTime = 1 s\n");
    const auto s = gc::readSolverLog(log);
    EXPECT_EQ(s.steps, 3);
    EXPECT_DOUBLE_EQ(s.minDeltaT, 0.0005);
    EXPECT_DOUBLE_EQ(s.lastTime, 0.002);
}

TEST(Benchmark, OnlyTheSolversLinesCount) {
    // blockMesh before the solver, reconstructPar after it (a multi-rank
    // run), and a resumed solver appending to the same log
    const fs::path log = fs::path(::testing::TempDir()) / "gc-bench-log-parts";
    gc::writeFileAtomically(log,
                            "Create time\nEnd\nTime = 0\nEnd\n"
                            "Starting time loop\ndeltaT = 0.001\nTime = 0.001\ndeltaT = 0.001\nTime = 0.002\n"
                            "End\nTime = 0.001\nTime = 0.002\nEnd\n"
                            "Starting time loop\ndeltaT = 0.002\nTime = 0.004\nEnd\nTime = 0.004\n");
    const auto s = gc::readSolverLog(log);
    EXPECT_EQ(s.steps, 3);
    EXPECT_DOUBLE_EQ(s.maxDeltaT, 0.002);
    EXPECT_DOUBLE_EQ(s.lastTime, 0.004);
}

TEST(Benchmark, FiguresPerCoreAndPerSimulatedSecond) {
    gc::BenchResult r;
    r.ranks = 2;
    r.cells = 7500;
    r.log.steps = 400;
    r.log.lastTime = 0.2;
    r.wallSeconds = 10;
    EXPECT_DOUBLE_EQ(r.meanDeltaT(), 0.0005);
    EXPECT_DOUBLE_EQ(r.wallPerSimulatedSecond(), 50);
    EXPECT_DOUBLE_EQ(r.cellStepsPerCoreSecond(), 7500.0 * 400 / (10 * 2));
}

TEST(Benchmark, TableGivesTheRatioPerRankCount) {
    gc::BenchResult ours, reference;
    ours.solver = "granularTwoPhaseFoam";
    reference.solver = "twoPhaseEulerFoam";
    for (auto* r : {&ours, &reference}) {
        r->cells = 100;
        r->log.steps = 10;
        r->log.lastTime = 1;
    }
    ours.wallSeconds = 1;
    reference.wallSeconds = 4;
    const std::string table = gc::benchTable({ours, reference});
    EXPECT_NE(table.find("ratio ours / twoPhaseEulerFoam on 1 rank: cell-steps/s/core 4.00, "
                         "wall per simulated second 0.25"),
              std::string::npos)
        << table;
    reference.failure = "diverged";
    const std::string failed = gc::benchTable({ours, reference});
    EXPECT_NE(failed.find("FAILED: diverged"), std::string::npos);
    EXPECT_EQ(failed.find("ratio"), std::string::npos);
}
