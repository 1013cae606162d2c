// packingPimpleControl (the outer loop that follows the packing): a step
// after one in which the dense packing changed by less than quietDeltaC
// takes nQuietOuterCorrectors iterations, its last one final; the first
// step of a run never does; without the keyword every step takes
// nOuterCorrectors; the mixture predictor takes the cells' residual unless
// predictorResidual is face, then the share predictorRelaxation of the face
// system's; bad values are refused with the allowed range.
#include "OpenFOAMCase.hpp"
#include "packingPimpleControl.H"

#include <gtest/gtest.h>

#include <string>

using gc::test::bedMesh;
using gc::test::dictionaryFrom;

namespace {

// The bed mesh with the given PIMPLE dictionary in its fvSolution
Foam::fvMesh& meshWithPimple(const char* pimple) {
    Foam::fvMesh& mesh = bedMesh();
    static_cast<Foam::solution&>(mesh).set("PIMPLE", dictionaryFrom(pimple));
    return mesh;
}

struct Iterations {
    int count = 0;
    bool lastFinal = false;
};

// The outer iterations of one step, and whether the last one was final
Iterations outerIterations(Foam::packingPimpleControl& pimple) {
    Iterations it;
    while (pimple.loop()) {
        ++it.count;
        it.lastFinal = pimple.finalIter();
    }
    return it;
}

void advance(Foam::fvMesh& mesh) { ++const_cast<Foam::Time&>(mesh.time()); }

// A PIMPLE dictionary the control refuses, naming the allowed range
void expectRefused(const char* pimpleDict, const char* allowed) {
    Foam::fvMesh& mesh = meshWithPimple(pimpleDict);
    try {
        Foam::packingPimpleControl pimple(mesh);
        ADD_FAILURE() << "accepted: " << pimpleDict;
    } catch (const Foam::error& e) {
        EXPECT_NE(std::string(e.message()).find(allowed), std::string::npos) << e.message();
    }
}

const char* const kQuiet = "nOuterCorrectors 3; nQuietOuterCorrectors 1; quietDeltaC 5e-5;";

}  // namespace

TEST(PackingPimpleControl, QuietStepTakesTheQuietCountAndEndsFinal) {
    Foam::fvMesh& mesh = meshWithPimple(kQuiet);
    Foam::packingPimpleControl pimple(mesh);
    ASSERT_EQ(pimple.nQuietCorrPIMPLE(), 1);

    pimple.setDenseChange(0);  // the run's first step: nothing measured yet
    EXPECT_FALSE(pimple.quiet());
    EXPECT_EQ(outerIterations(pimple).count, 3);

    advance(mesh);
    pimple.setDenseChange(4.9e-5);
    EXPECT_TRUE(pimple.quiet());
    const Iterations quiet = outerIterations(pimple);
    EXPECT_EQ(quiet.count, 1);
    EXPECT_TRUE(quiet.lastFinal) << "a quiet step's one iteration solves to the Final tolerances";

    advance(mesh);
    pimple.setDenseChange(5e-5);
    EXPECT_FALSE(pimple.quiet());
    const Iterations busy = outerIterations(pimple);
    EXPECT_EQ(busy.count, 3);
    EXPECT_TRUE(busy.lastFinal);
}

TEST(PackingPimpleControl, WithoutTheQuietCountEveryStepTakesTheOuterCount) {
    Foam::fvMesh& mesh = meshWithPimple("nOuterCorrectors 2;");
    Foam::packingPimpleControl pimple(mesh);
    advance(mesh);
    pimple.setDenseChange(0);
    EXPECT_FALSE(pimple.quiet());
    EXPECT_EQ(outerIterations(pimple).count, 2);
}

TEST(PackingPimpleControl, BadQuietControlsAreRefusedWithTheAllowedRange) {
    const std::pair<const char*, const char*> cases[] = {
        {"nOuterCorrectors 3; nQuietOuterCorrectors 0; quietDeltaC 5e-5;", "allowed 1 or more"},
        {"nOuterCorrectors 3; nQuietOuterCorrectors 1; quietDeltaC 0;", "allowed 0 < quietDeltaC < 1"},
    };
    for (const auto& [pimpleDict, allowed] : cases) expectRefused(pimpleDict, allowed);
    EXPECT_THROW(Foam::packingPimpleControl pimple(meshWithPimple("nOuterCorrectors 3; nQuietOuterCorrectors 1;")),
                 Foam::error)
        << "quietDeltaC is needed with nQuietOuterCorrectors";
}

TEST(PackingPimpleControl, ThePredictorTakesTheCellsResidualUnlessTheFacesIsNamed) {
    Foam::packingPimpleControl cells(meshWithPimple("nOuterCorrectors 3;"));
    EXPECT_EQ(cells.faceResidualShare(), 0);
    Foam::packingPimpleControl faces(
        meshWithPimple("nOuterCorrectors 3; predictorResidual face; predictorRelaxation 0.5;"));
    EXPECT_EQ(faces.faceResidualShare(), 0.5);
}

TEST(PackingPimpleControl, BadPredictorControlsAreRefusedWithTheAllowedRange) {
    const std::pair<const char*, const char*> cases[] = {
        {"nOuterCorrectors 3; predictorResidual faces;", "allowed cell or face"},
        {"nOuterCorrectors 3; predictorResidual face; predictorRelaxation 0;",
         "allowed 0 < predictorRelaxation <= 1"},
        {"nOuterCorrectors 3; predictorResidual face; predictorRelaxation 1.2;",
         "allowed 0 < predictorRelaxation <= 1"},
    };
    for (const auto& [pimpleDict, allowed] : cases) expectRefused(pimpleDict, allowed);
}
