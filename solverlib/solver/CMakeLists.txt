# The solver application: the main loop and the equations it includes.
add_executable(granularTwoPhaseFoam granularTwoPhaseFoam/granularTwoPhaseFoam.C)
target_include_directories(granularTwoPhaseFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/granularTwoPhaseFoam)
target_link_libraries(granularTwoPhaseFoam PRIVATE granularCollapseModels granularCollapseNumerics
    OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
