// The blockMesh case of the test fixture, loaded once: Time and fvMesh.
#pragma once

#include "IStringStream.H"
#include "Time.H"
#include "fvMesh.H"

#include <memory>

namespace gc::test {

inline Foam::fvMesh& columnMesh() {
    static Foam::Time runTime(Foam::Time::controlDictName, Foam::fileName(GC_TEST_CASES),
                              Foam::fileName("column"), Foam::word("system"),
                              Foam::word("constant"), false);
    static Foam::fvMesh mesh(Foam::IOobject(Foam::fvMesh::defaultRegion, runTime.timeName(),
                                            runTime, Foam::IOobject::MUST_READ));
    return mesh;
}

inline Foam::dictionary dictionaryFrom(const char* text) {
    Foam::IStringStream is(text);
    return Foam::dictionary(is);
}

}  // namespace gc::test
