# The solver application.
add_executable(granularTwoPhaseFoam granularTwoPhaseFoam/granularTwoPhaseFoam.C
    granularTwoPhaseFoam/faceReconstruction.C
    granularTwoPhaseFoam/timeStepLanding.C
    granularTwoPhaseFoam/componentSolve.C
    granularTwoPhaseFoam/packingCompression.C)
target_include_directories(granularTwoPhaseFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/granularTwoPhaseFoam)
target_link_libraries(granularTwoPhaseFoam PRIVATE granularCollapseModels
    OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
