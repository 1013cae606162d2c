// A campaign's page names the runs whose grains left the fine cells of a
// graded grid, so that a table made on the default grid cannot hide them.
#include "SyntheticRun.hpp"
#include "report/FineCellsNote.hpp"
#include "run/RunState.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using gc::test::syntheticRun;

namespace {

// The synthetic run (L(c=0.1) up to 0.16 m, H(c=0.1) up to 0.05 m), finished,
// on a grid whose fine cells end at fineLength along x.
fs::path finishedRun(const std::string& name, double fineLength) {
    const fs::path run = syntheticRun(name);
    std::ofstream(run / "case-spec.ini") << "case.name = synthetic\nmesh.fine_length = " << fineLength
                                         << "\nmesh.fine_height = 0.06\nmesh.coarse_cell_size = 0.004\n";
    gc::RunState done;
    done.status = gc::RunStatus::Done;
    gc::writeRunState(run, done);
    return run;
}

}  // namespace

TEST(FineCellsNote, NamesTheRunsThatLeftTheFineCellsAndHowFar) {
    const fs::path within = finishedRun("page-within", 0.18);
    const fs::path past = finishedRun("page-past", 0.15);
    EXPECT_EQ(gc::fineCellsNote({within}), "") << "grains on the fine cells: nothing to say";
    const std::string note = gc::fineCellsNote({within, past});
    EXPECT_NE(note.find("page-past (1.00 cm)"), std::string::npos) << note;
    EXPECT_EQ(note.find("page-within"), std::string::npos) << note;
}

TEST(FineCellsNote, LeavesOutRunsThatAreNotDone) {
    const fs::path past = finishedRun("page-failed", 0.15);
    gc::RunState failed;
    failed.status = gc::RunStatus::Failed;
    gc::writeRunState(past, failed);
    EXPECT_EQ(gc::fineCellsNote({past}), "") << "a failed run's rows show - already";
}
