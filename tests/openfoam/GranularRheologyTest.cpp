// granularRheology on a mesh: the solid viscosity on the bed's faces is
// Eq. (17) at the wall face (its shear rate, the load extrapolated to it or
// the weight of the wall cell's grains that their contacts carry, whichever
// is larger), so that the bed's shear stress is the Coulomb stress of that
// load.
#include "OpenFOAMCase.hpp"
#include "closures/SolidStress.hpp"
#include "grainFilm.H"
#include "granularRheology.H"

#include <gtest/gtest.h>

#include <cmath>

namespace cl = gc::closures;
using gc::test::bedMesh;
using gc::test::dictionaryFrom;

namespace {

// Rows of the 3 x 3 bed, bottom up: packed harder towards the bed
constexpr double kRowC[] = {0.562, 0.558, 0.555};
constexpr double kShear = 2;       // du/dy in the cells [1/s]
constexpr double kExtension = 5;   // du/dx in the cells [1/s], zero on the bed itself
constexpr double kCell = 0.01;     // [m]
constexpr double kDSmall = 1e-6;   // granularRheology's default [1/s]
constexpr double kNuMax = 1;       // [m2/s]
constexpr double kCGap = 1e-3;

struct BedFields {
    Foam::volScalarField c;
    Foam::volVectorField Us;
    Foam::volVectorField grainLoad;  // what the grains' contacts carry [N/m3]
};

// The bed's rows at concentrations rowC (bottom up), sheared and stretched,
// the grains' contacts carrying load (per unit volume) in every cell
BedFields bedFields(Foam::fvMesh& mesh, const double (&rowC)[3], const Foam::vector& load) {
    BedFields f{
        Foam::volScalarField(Foam::IOobject("c", mesh.time().timeName(), mesh), mesh,
                             Foam::dimensionedScalar("c", Foam::dimless, 0), "zeroGradient"),
        Foam::volVectorField(Foam::IOobject("Us", mesh.time().timeName(), mesh), mesh,
                             Foam::dimensionedVector("Us", Foam::dimVelocity, Foam::Zero),
                             Foam::wordList{"noSlip", "slip", "empty"}),
        Foam::volVectorField(Foam::IOobject("grainLoad", mesh.time().timeName(), mesh), mesh,
                             Foam::dimensionedVector("grainLoad", Foam::dimForce / Foam::dimVolume,
                                                     load),
                             "zeroGradient")};
    forAll(f.c, celli) {
        const Foam::vector& x = mesh.C()[celli];
        f.c[celli] = rowC[celli / 3];
        f.Us[celli] = Foam::vector(kShear * x.y() + kExtension * x.x(), -kExtension * x.y(), 0);
    }
    f.c.correctBoundaryConditions();
    f.Us.correctBoundaryConditions();
    return f;
}

Foam::vector gravity(const cl::Material& material) { return Foam::vector(0, -material.g, 0); }

// Simple shear at the no-slip bed face under the bed cell's centre x:
// D = gamma/2, gamma = u / (dx/2)
double bedShearRate(int face) {
    const double x = (face + 0.5) * kCell;
    const double uWallCell = kShear * 0.5 * kCell + kExtension * x;
    return uWallCell / (0.5 * kCell);
}

// Eq. (17) with Eq. (14) on a face in simple shear at gamma, for grains at c
// carrying the load c p_se there
double shearedFaceViscosity(double c, double load, double gamma, const cl::ModelParameters& params,
                    const cl::Material& material) {
    const double pse = load / c;
    const double D = std::sqrt(0.25 * gamma * gamma + kDSmall * kDSmall);
    const double psr = cl::rheologicalPressure(c, D, params, material);
    const double eta = cl::frictionCoefficientAt(c, pse + psr, D, params, material);
    return std::min(cl::viscoPlasticViscosity(psr, pse, eta, D, material), kNuMax);
}

// The submerged weight per unit volume of grains at c, resting (the fluid
// carries none of it), along gravity
Foam::vector restingWeight(double c, const cl::Material& material) {
    return Foam::vector(0, -c * (material.rhoS - material.rhoF) * material.g, 0);
}

// The bed's rows at rowC, each resting with its weight
Foam::volVectorField restingLoad(Foam::fvMesh& mesh, const double (&rowC)[3],
                                 const cl::Material& material) {
    Foam::volVectorField f(Foam::IOobject("grainLoad", mesh.time().timeName(), mesh), mesh,
                           Foam::dimensionedVector("grainLoad", Foam::dimForce / Foam::dimVolume,
                                                   Foam::Zero),
                           "zeroGradient");
    forAll(f, celli) { f[celli] = restingWeight(rowC[celli / 3], material); }
    f.correctBoundaryConditions();
    return f;
}

// Corrected with the bed's three rows at c = rows, the solid at
// velocity(x) at each cell centre x, under the load of their grains at rest
template <class Velocity>
void correctMoving(Foam::granularRheology& rheology, const double (&rows)[3], Velocity velocity) {
    Foam::fvMesh& mesh = bedMesh();
    BedFields f = bedFields(mesh, rows, Foam::Zero);
    forAll(f.Us, celli) { f.Us[celli] = velocity(mesh.C()[celli]); }
    f.Us.correctBoundaryConditions();
    rheology.correct(f.c, f.Us, restingLoad(mesh, rows, cl::Material{}));
}

// In simple shear u_s = (shear y, 0, 0)
void correctInShear(Foam::granularRheology& rheology, const double (&rows)[3], double shear) {
    correctMoving(rheology, rows, [shear](const Foam::vector& x) { return Foam::vector(shear * x.y(), 0, 0); });
}

// The rest-criterion tests' settled cells: the rows settle at 0.52 and the
// two lower compact by 0.003 (the top row too loose to touch), corrected
// each time by move(rheology, rows)
template <class Move>
void settleAndCompact(Foam::granularRheology& rheology, Move move) {
    constexpr double kSettling[] = {0.52, 0.52, 0.45};
    constexpr double kCompacted[] = {0.523, 0.523, 0.45};
    move(rheology, kSettling);
    move(rheology, kCompacted);
}

// p_se of those cells with their contacts kept: Eq. (13) 0.003 above c_o
double keptContactPressure() { return cl::elasticPressure(0.553, cl::ModelParameters{}); }

// Two rheologies on the bed mesh with the settledContacts dictionaries of
// a reference rest criterion and of the one under test
struct RestCriteria {
    Foam::granularRheology reference, tested;
    RestCriteria(const char* referenceDict, const char* testedDict)
        : reference(bedMesh(), dictionaryFrom(referenceDict), cl::Material{}, gravity(cl::Material{})),
          tested(bedMesh(), dictionaryFrom(testedDict), cl::Material{}, gravity(cl::Material{})) {}
};

// p_se of the three cells of the row from cell `first` against expected
void expectRow(const Foam::granularRheology& rheology, int first, double expected, const char* what) {
    for (int celli = first; celli < first + 3; ++celli) {
        EXPECT_NEAR(rheology.pse()[celli], expected, 1e-9 * expected) << what << ", cell " << celli;
    }
}

// The solid sliding over the bed as a block at speed [m/s]
auto slidingAt(double speed) {
    return [speed](Foam::granularRheology& r, const double (&rows)[3]) {
        correctMoving(r, rows, [speed](const Foam::vector&) { return Foam::vector(speed, 0, 0); });
    };
}

}  // namespace

TEST(GranularRheology, BedViscosityIsEq17AtTheWallFace) {
    Foam::fvMesh& mesh = bedMesh();
    ASSERT_EQ(mesh.nCells(), 9);
    const Foam::label bottom = mesh.boundaryMesh().findPatchID("bottom");
    ASSERT_EQ(bottom, 0);
    const cl::Material material;
    const cl::ModelParameters params;
    Foam::granularRheology rheology(mesh, dictionaryFrom(""), material, gravity(material));
    // The packing's own weight on the bed, well below its elastic load
    BedFields f = bedFields(mesh, kRowC, Foam::vector(0, -100, 0));
    rheology.correct(f.c, f.Us, f.grainLoad);

    const Foam::scalarField& nusBed = rheology.nus().boundaryField()[bottom];
    ASSERT_EQ(nusBed.size(), 3);
    for (int face = 0; face < 3; ++face) {
        // The bed cell above the face and the one above it
        const double cP = kRowC[0], cQ = kRowC[1];
        // Linear extrapolation of c p_se over half a cell to the bed
        const double loadP = cP * cl::elasticPressure(cP, params);
        const double loadQ = cQ * cl::elasticPressure(cQ, params);
        const double load = loadP + 0.5 * (loadP - loadQ);
        ASSERT_GT(load, 100 * kCell) << "the elastic load must be the larger";
        const double gamma = bedShearRate(face);
        const double nu = shearedFaceViscosity(cP, load, gamma, params, material);
        EXPECT_NEAR(nusBed[face], nu, 1e-12 * nu) << "bed face " << face;

        // So the bed's stress c rho_s nu gamma is the Coulomb stress of the
        // bed's load, eta (c p_s), whatever the wall cell's stretching
        const double D = 0.5 * gamma;
        const double psr = cl::rheologicalPressure(cP, D, params, material);
        const double eta = cl::frictionCoefficientAt(cP, load / cP + psr, D, params, material);
        const double stress = cP * material.rhoS * nusBed[face] * gamma;
        EXPECT_NEAR(stress, eta * (load + cP * psr), 1e-6 * stress) << "bed face " << face;
        EXPECT_LT(nu, kNuMax) << "the test must not sit on the cap";
    }
    ASSERT_LT(kRowC[0], params.cc - kCGap);

    // The slip walls keep the zero-gradient values of their cells
    const Foam::label walls = mesh.boundaryMesh().findPatchID("walls");
    const Foam::labelUList& wallCells = mesh.boundary()[walls].faceCells();
    forAll(wallCells, face) {
        EXPECT_EQ(rheology.nus().boundaryField()[walls][face], rheology.nus()[wallCells[face]]);
    }
}

TEST(GranularRheology, PartlyFilledBedCellLoadsTheBedWithItsGrainsWeight) {
    // A bottom row partly filled with grains (cell-averaged c below c_o: no
    // elastic pressure) under clear fluid
    constexpr double kRows[] = {0.3, 0, 0};
    Foam::fvMesh& mesh = bedMesh();
    const Foam::label bottom = mesh.boundaryMesh().findPatchID("bottom");
    const cl::Material material;
    const cl::ModelParameters params;
    ASSERT_LT(kRows[0], params.c0);
    Foam::granularRheology rheology(mesh, dictionaryFrom(""), material, gravity(material));
    const double rhoSc = material.rhoS * kRows[0];

    // Grains at rest on the bed: their contacts carry their submerged
    // weight, which the bed carries over the cell's thickness
    const double weight = kRows[0] * (material.rhoS - material.rhoF) * material.g;
    BedFields resting = bedFields(mesh, kRows, Foam::Zero);
    rheology.correct(resting.c, resting.Us, restingLoad(mesh, kRows, material));
    const Foam::surfaceScalarField onResting(rheology.filmFriction(resting.c, resting.Us));
    for (int face = 0; face < 3; ++face) {
        const double nu =
            shearedFaceViscosity(kRows[0], weight * kCell, bedShearRate(face), params, material);
        EXPECT_NEAR(onResting.boundaryField()[bottom][face], rhoSc * nu, 1e-12 * rhoSc * nu)
            << "bed face " << face;
        EXPECT_LT(nu, kNuMax) << "the test must not sit on the cap";
        // Eq. (17) itself, with no elastic pressure, stays the bed's viscosity
        const double bare = shearedFaceViscosity(kRows[0], 0, bedShearRate(face), params, material);
        EXPECT_NEAR(rheology.nus().boundaryField()[bottom][face], bare, 1e-12 * bare);
    }

    // A suspension whose weight the fluid carries, or grains pulled off the
    // bed, load it not at all
    for (const double upward : {0.0, 0.5 * weight}) {
        BedFields suspended = bedFields(mesh, kRows, Foam::vector(0, upward, 0));
        rheology.correct(suspended.c, suspended.Us, suspended.grainLoad);
        const Foam::surfaceScalarField onSuspended(rheology.filmFriction(suspended.c, suspended.Us));
        for (int face = 0; face < 3; ++face) {
            EXPECT_EQ(onSuspended.boundaryField()[bottom][face], 0)
                << "bed face " << face << ", upward load " << upward;
        }
    }
}

TEST(GrainFilm, FilmCellsPassTheirLoadDownAndPackedCellsStopIt) {
    Foam::fvMesh& mesh = bedMesh();
    const cl::Material material;
    const cl::ModelParameters params;
    const double w = (material.rhoS - material.rhoF) * material.g * kCell;  // per unit c
    Foam::grainFilm film(mesh, gravity(material));

    // Bottom up: packed, film, film. The packed row carries its own weight
    // and the whole film's.
    constexpr double kFilmOnPacking[] = {0.56, 0.3, 0.1};
    BedFields f = bedFields(mesh, kFilmOnPacking, Foam::Zero);
    film.correct(f.c, restingLoad(mesh, kFilmOnPacking, material), params.c0);
    const double onPacking[] = {(0.56 + 0.3 + 0.1) * w, (0.3 + 0.1) * w, 0.1 * w};
    forAll(f.c, celli) {
        EXPECT_NEAR(film.load()[celli], onPacking[celli / 3], 1e-12 * w) << "cell " << celli;
    }

    // Bottom up: film, packed, film. What rests on the packed row reaches
    // further down through Eq. (13), not through the film's load.
    constexpr double kPackedInBetween[] = {0.3, 0.56, 0.1};
    BedFields g = bedFields(mesh, kPackedInBetween, Foam::Zero);
    film.correct(g.c, restingLoad(mesh, kPackedInBetween, material), params.c0);
    const double inBetween[] = {0.3 * w, (0.56 + 0.1) * w, 0.1 * w};
    forAll(g.c, celli) {
        EXPECT_NEAR(film.load()[celli], inBetween[celli / 3], 1e-12 * w) << "cell " << celli;
    }
}

TEST(GranularRheology, FilmFrictionIsTheCoulombStressOfTheFilmsLoad) {
    constexpr double kRows[] = {0.56, 0.3, 0.1};
    Foam::fvMesh& mesh = bedMesh();
    const cl::Material material;
    const cl::ModelParameters params;
    const double w = (material.rhoS - material.rhoF) * material.g * kCell;
    Foam::granularRheology rheology(mesh, dictionaryFrom(""), material, gravity(material));
    BedFields f = bedFields(mesh, kRows, Foam::Zero);
    rheology.correct(f.c, f.Us, restingLoad(mesh, kRows, material));
    const Foam::surfaceScalarField friction(rheology.filmFriction(f.c, f.Us));

    int horizontal = 0;
    forAll(mesh.owner(), facei) {
        const Foam::vector& S = mesh.Sf()[facei];
        if (std::abs(S.x()) > 0) {
            // A face along gravity carries no film
            EXPECT_EQ(friction[facei], 0) << "face " << facei;
            continue;
        }
        // The face under the upper cell, sheared by the jump of u_x across it
        // (u_y, normal to it, does not shear it): gamma = du/dy
        const int upperRow = std::max(mesh.owner()[facei], mesh.neighbour()[facei]) / 3;
        const double c = kRows[upperRow];
        const double load = (upperRow == 1 ? 0.3 + 0.1 : 0.1) * w;
        const double nu = shearedFaceViscosity(c, load, kShear, params, material);
        EXPECT_NEAR(friction[facei], c * material.rhoS * nu, 1e-9 * c * material.rhoS * nu)
            << "face " << facei;
        EXPECT_LT(nu, kNuMax) << "the test must not sit on the cap";

        // Its stress is eta(I) times the film's load (with Eq. (16)'s part)
        const double D = 0.5 * kShear;
        const double psr = cl::rheologicalPressure(c, D, params, material);
        const double eta = cl::frictionCoefficientAt(c, load / c + psr, D, params, material);
        EXPECT_NEAR(friction[facei] * kShear, eta * (load + c * psr), 1e-6 * eta * load);
        ++horizontal;
    }
    EXPECT_EQ(horizontal, 6);
}

TEST(GranularRheology, FilmFrictionSwitchedOffLeavesEq17AsWrittenBelowCo) {
    constexpr double kRows[] = {0.56, 0.3, 0.1};
    Foam::fvMesh& mesh = bedMesh();
    const cl::Material material;
    Foam::granularRheology withFilms(mesh, dictionaryFrom(""), material, gravity(material));
    Foam::granularRheology paper(mesh, dictionaryFrom("filmFriction { active no; }"), material,
                                 gravity(material));
    BedFields f = bedFields(mesh, kRows, Foam::Zero);
    const Foam::volVectorField load(restingLoad(mesh, kRows, material));
    withFilms.correct(f.c, f.Us, load);
    paper.correct(f.c, f.Us, load);
    const Foam::surfaceScalarField on(withFilms.filmFriction(f.c, f.Us));
    const Foam::surfaceScalarField off(paper.filmFriction(f.c, f.Us));

    ASSERT_GT(Foam::max(on).value(), 0) << "the films must carry friction when it is on";
    EXPECT_EQ(Foam::max(off).value(), 0);
    EXPECT_EQ(Foam::min(off).value(), 0);
    // Everything else is the same closure
    forAll(f.c, celli) {
        EXPECT_EQ(paper.nus()[celli], withFilms.nus()[celli]) << "cell " << celli;
        EXPECT_EQ(paper.pse()[celli], withFilms.pse()[celli]) << "cell " << celli;
    }
}

TEST(GranularRheology, SettledGrainsGainContactPressureAsTheyCompactAndLoseItUnderShear) {
    Foam::fvMesh& mesh = bedMesh();
    const cl::Material material;
    const cl::ModelParameters params;
    const char* on = "settledContacts { active yes; c_settled 0.5; }";
    Foam::granularRheology settled(mesh, dictionaryFrom(on), material, gravity(material));
    Foam::granularRheology paper(mesh, dictionaryFrom(""), material, gravity(material));

    // At rest, below c_o: the bottom rows settle at 0.52, the top one is too loose
    constexpr double kSettling[] = {0.52, 0.52, 0.45};
    correctInShear(settled, kSettling, 0);
    const Foam::volScalarField& pse = settled.pse();
    forAll(pse, celli) { EXPECT_EQ(pse[celli], 0) << "cell " << celli; }

    // Compacted by 0.003 at rest: the pressure Eq. (13) gives 0.003 above c_o
    constexpr double kCompacted[] = {0.523, 0.52, 0.45};
    correctInShear(settled, kCompacted, 0);
    correctInShear(paper, kCompacted, 0);
    const double expected = cl::elasticPressure(0.553, params);
    ASSERT_GT(expected, 10.0);
    for (int celli = 0; celli < 3; ++celli) {
        EXPECT_NEAR(pse[celli], expected, 1e-9 * expected) << "bottom row, cell " << celli;
        EXPECT_EQ(pse[celli + 3], 0) << "middle row, cell " << celli;
        EXPECT_EQ(pse[celli + 6], 0) << "loose top row, cell " << celli;
        EXPECT_EQ(paper.pse()[celli], 0) << "Eq. (13) as written, cell " << celli;
    }

    // Sheared at 10 1/s (D = 5 1/s, above w(c)/d ~ 0.5 1/s): contacts broken
    correctInShear(settled, kCompacted, 10);
    forAll(pse, celli) { EXPECT_EQ(pse[celli], 0) << "sheared, cell " << celli; }
}

TEST(GranularRheology, RestShearFactorKeepsTheContactsOfSlowlyShearedGrains) {
    RestCriteria rest("settledContacts { active yes; c_settled 0.5; }",
                      "settledContacts { active yes; c_settled 0.5; rest_shear_factor 30; }");
    // Sheared at 2 1/s (D = 1 1/s): twice w(c)/d at c = 0.52 (0.48 1/s), a
    // fifteenth of 30 times it
    const auto shearedAt2 = [](Foam::granularRheology& r, const double (&rows)[3]) { correctInShear(r, rows, 2); };
    settleAndCompact(rest.reference, shearedAt2);
    settleAndCompact(rest.tested, shearedAt2);
    const double expected = keptContactPressure();
    expectRow(rest.reference, 0, 0, "contacts broken");
    expectRow(rest.tested, 0, expected, "contacts kept");
}

TEST(GranularRheology, RestSpeedBreaksTheContactsOfASlidingBlock) {
    RestCriteria rest("settledContacts { active yes; rest_shear_factor 30; }",
                      "settledContacts { active yes; rest_shear_factor 30; rest_speed yes; }");
    // Sliding at 1 cm/s, a grain in 1/44 s where 30 w(c)/d is 14 1/s;
    // above the bottom row nothing shears them
    settleAndCompact(rest.reference, slidingAt(0.01));
    settleAndCompact(rest.tested, slidingAt(0.01));
    const double expected = keptContactPressure();
    expectRow(rest.reference, 3, expected, "unsheared: at rest");
    expectRow(rest.tested, 3, 0, "sliding: moving");
    // Creeping at 1 mm/s (4.4 1/s) they keep their contacts
    settleAndCompact(rest.tested, slidingAt(0.001));
    expectRow(rest.tested, 3, expected, "creeping");
}
