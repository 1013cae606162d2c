// The blockMesh cases of the test fixture, each loaded once: Time and fvMesh.
#pragma once

#include "IStringStream.H"
#include "Time.H"
#include "fvMesh.H"

#include <map>
#include <memory>
#include <string>

namespace gc::test {

// The mesh of test case <name> under GC_TEST_CASES
inline Foam::fvMesh& caseMesh(const std::string& name) {
    struct Case {
        std::unique_ptr<Foam::Time> runTime;
        std::unique_ptr<Foam::fvMesh> mesh;  // after runTime: destroyed first
    };
    static std::map<std::string, Case> cases;
    Case& entry = cases[name];
    if (!entry.mesh) {
        entry.runTime = std::make_unique<Foam::Time>(
            Foam::Time::controlDictName, Foam::fileName(GC_TEST_CASES), Foam::fileName(name),
            Foam::word("system"), Foam::word("constant"), false);
        entry.mesh = std::make_unique<Foam::fvMesh>(Foam::IOobject(
            Foam::fvMesh::defaultRegion, entry.runTime->timeName(), *entry.runTime,
            Foam::IOobject::MUST_READ));
    }
    return *entry.mesh;
}

// Four cells in a row, with constant/granularProperties
inline Foam::fvMesh& columnMesh() { return caseMesh("column"); }

// Three by three cells of 1 cm on a patch "bottom"
inline Foam::fvMesh& bedMesh() { return caseMesh("bed"); }

inline Foam::dictionary dictionaryFrom(const char* text) {
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}

}  // namespace gc::test
