# The solver's numerical building blocks (the solve of a vector equation by
# components, the packing limiter, the packing's change over a step, the
# face reconstruction of cell values, the old face flux in the time
# derivative, the outer loop that follows the packing, the time step's
# landing on write times): one shared library, built once and linked by the
# solver and the OpenFOAM tests.
add_library(granularCollapseNumerics SHARED
    componentSolve.C
    faceReconstruction.C
    fluxMemory.C
    packingChange.C
    packingCompression.C
    packingPimpleControl.C
    timeStepLanding.C)
target_include_directories(granularCollapseNumerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granularCollapseNumerics
    PUBLIC gc_closures OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
