// gtest main for tests that use OpenFOAM: fatal errors become exceptions,
// so a test can assert on their message instead of the process exiting.
#include "error.H"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    return RUN_ALL_TESTS();
}
