# Function objects loaded by a case's controlDict (libs (...)).
add_library(granularCollapseFunctionObjects SHARED
    collapseDiagnostics/collapseDiagnostics.C)
target_include_directories(granularCollapseFunctionObjects PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}/collapseDiagnostics)
target_link_libraries(granularCollapseFunctionObjects
    PUBLIC gc_diagnostics OpenFOAM::finiteVolume OpenFOAM::meshTools OpenFOAM::OpenFOAM)
