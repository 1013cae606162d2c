// packingChange (the step's packing change, the maxDeltaC limit): on a row
// of four cells, against hand values: the change of the cells above c_o;
// of cells below c_o whose grains keep settled contacts; never of a cell
// whose grains came into or out of contact over the step.
#include "OpenFOAMCase.hpp"
#include "packingChange.H"

#include <gtest/gtest.h>

#include <array>

using gc::test::columnMesh;

namespace {

constexpr double kC0 = 0.55;

using Row = std::array<double, 4>;

Foam::volScalarField rowField(const char* name, const Row& values) {
    Foam::fvMesh& mesh = columnMesh();
    Foam::volScalarField f(Foam::IOobject(name, mesh.time().timeName(), mesh), mesh,
                           Foam::dimensionedScalar(name, Foam::dimless, 0),
                           Foam::wordList{"zeroGradient", "empty"});
    forAll(f, celli) f[celli] = values[celli];
    return f;
}

// c went from `before` to `after` over the step
Foam::volScalarField stepped(const Row& before, const Row& after) {
    Foam::volScalarField c(rowField("c", before));
    c.oldTime();  // keeps `before` as the old time
    forAll(c, celli) c[celli] = after[celli];
    return c;
}

double change(const Row& before, const Row& after, const Row& onset) {
    return Foam::packingChange(stepped(before, after), rowField("cContactOnset", onset), kC0);
}

constexpr Row kNoContacts{kC0, kC0, kC0, kC0};

}  // namespace

TEST(PackingChange, IsTheLargestChangeAboveCoWithoutSettledContacts) {
    // A packed cell compacting by 2e-3, one dilating by 1e-3, a front
    // filling a cell past c_o and a dilute cell changing by 0.1
    const Row before{0.570, 0.580, 0.50, 0.10};
    const Row after{0.572, 0.579, 0.56, 0.20};
    EXPECT_NEAR(change(before, after, kNoContacts), 2e-3, 1e-12);
    EXPECT_EQ(change({0.50, 0.45, 0.10, 0.0}, {0.54, 0.40, 0.30, 0.1}, kNoContacts), 0.0);
}

TEST(PackingChange, WatchesGrainsKeepingTheContactsTheySettledWith) {
    // The third cell's grains settled at 0.50 and keep their contacts: its
    // compaction to 0.53 is a packing's, where without the contacts it is
    // a dilute cell's; the fourth fills past the 0.52 its grains settled
    // at, a front's business
    const Row before{0.570, 0.580, 0.51, 0.51};
    const Row after{0.572, 0.579, 0.53, 0.56};
    EXPECT_NEAR(change(before, after, {kC0, kC0, 0.50, 0.52}), 0.02, 1e-12);
    EXPECT_NEAR(change(before, after, kNoContacts), 2e-3, 1e-12);
    // A prepared packing's onset above c_o does not hide its cells' change
    EXPECT_NEAR(change(before, after, {0.575, 0.575, kC0, kC0}), 2e-3, 1e-12);
}
