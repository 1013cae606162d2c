// Reading constant/granularProperties of the test case into the closure structs.
#include "IOdictionary.H"
#include "OpenFOAMCase.hpp"
#include "granularProperties.H"

#include <gtest/gtest.h>

using gc::test::columnMesh;
using gc::test::dictionaryFrom;

namespace {

Foam::IOdictionary caseProperties() {
    Foam::fvMesh& mesh = columnMesh();
    return Foam::IOdictionary(Foam::IOobject("granularProperties", mesh.time().constant(), mesh,
                                             Foam::IOobject::MUST_READ));
}

}  // namespace

TEST(GranularProperties, ReadsMaterialAndTable1WithDefaults) {
    const auto dict = caseProperties();
    const auto m = Foam::granularProperties::readMaterial(dict, 9.81);
    EXPECT_DOUBLE_EQ(m.rhoF, 1010);
    EXPECT_DOUBLE_EQ(m.nuF, 1.2e-5);
    EXPECT_DOUBLE_EQ(m.d, 225e-6);
    EXPECT_DOUBLE_EQ(m.g, 9.81);
    const auto p = Foam::granularProperties::readModelParameters(dict);
    EXPECT_DOUBLE_EQ(p.b, 2.5);    // set in the case
    EXPECT_DOUBLE_EQ(p.K, 1e7);    // set with dimensions
    EXPECT_DOUBLE_EQ(p.cc, 0.585); // Table 1 default
    EXPECT_DOUBLE_EQ(p.eta2, 0.82);
}

TEST(GranularProperties, WrongDimensionsAreAnError) {
    const auto dict = dictionaryFrom("rho_f [0 1 0 0 0 0 0] 1010; nu_f 1e-6; rho_s 2500; d 1e-4;");
    EXPECT_THROW(Foam::granularProperties::readMaterial(dict, 9.81), Foam::error);
}

TEST(GranularProperties, OutOfRangeValueNamesKeywordAndRange) {
    const auto dict = dictionaryFrom("c_o 0.6;");
    try {
        Foam::granularProperties::readModelParameters(dict);
        FAIL() << "c_o > c_c was accepted";
    } catch (const Foam::IOerror& e) {
        const std::string message = e.message();
        EXPECT_NE(message.find("'c_o' = 0.6 is out of range: allowed 0 < c_o < c_c (0.585)"),
                  std::string::npos)
            << message;
    }
}

TEST(GranularProperties, MissingMaterialEntryIsAnError) {
    EXPECT_THROW(Foam::granularProperties::readMaterial(dictionaryFrom("rho_f 1010;"), 9.81),
                 Foam::error);
}

TEST(GranularProperties, RegularisationDefaultsAreTheClosures) {
    const gc::closures::ModelParameters p;
    const auto r = Foam::granularProperties::readRegularisation(dictionaryFrom(""), p);
    const gc::closures::Regularisation defaults;
    EXPECT_EQ(r.DSmall, defaults.DSmall);
    EXPECT_EQ(r.nuMax, defaults.nuMax);
    EXPECT_EQ(r.cGap, defaults.cGap);
    EXPECT_EQ(r.cResidual, defaults.cResidual);
    EXPECT_EQ(r.packingCompression, defaults.packingCompression);
    EXPECT_EQ(r.packingCompressionCells, defaults.packingCompressionCells);
}

TEST(GranularProperties, RegularisationReadsTheEarlierKeywordsToo) {
    const gc::closures::ModelParameters p;
    const auto now = Foam::granularProperties::readRegularisation(
        dictionaryFrom("nu_max 2; packing_compression 1; packing_compression_cells 3;"), p);
    const auto earlier = Foam::granularProperties::readRegularisation(
        dictionaryFrom("nuMax 2; packingCompression 1; packingCompressionCells 3;"), p);
    EXPECT_EQ(now.nuMax, 2);
    EXPECT_EQ(earlier.nuMax, 2);
    EXPECT_EQ(now.packingCompression, 1);
    EXPECT_EQ(earlier.packingCompression, 1);
    EXPECT_EQ(now.packingCompressionCells, 3);
    EXPECT_EQ(earlier.packingCompressionCells, 3);
}

TEST(GranularProperties, OutOfRangeRegularisationNamesTheKeyword) {
    const auto messageOf = [](const char* entries) -> std::string {
        try {
            Foam::granularProperties::readRegularisation(dictionaryFrom(entries), gc::closures::ModelParameters{});
        } catch (const Foam::error& e) {
            return e.message();
        }
        return "no error";
    };
    EXPECT_NE(messageOf("packing_compression -1;").find("'packing_compression' = -1 is out of range: allowed >= 0"),
              std::string::npos);
    EXPECT_NE(messageOf("packing_compression_cells 0;")
                  .find("'packing_compression_cells' = 0 is out of range: allowed a whole number >= 1"),
              std::string::npos);
    EXPECT_NE(messageOf("c_gap 0.6;").find("'c_gap' = 0.6 is out of range: allowed 0 < c_gap < c_c (0.585)"),
              std::string::npos);
}
