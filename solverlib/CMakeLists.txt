# The closures: plain C++17, no OpenFOAM. One copy of every formula, linked
# by the solver, the CLI and the tests.
add_library(gc_closures STATIC
    closures/Parameters.cpp
    closures/Regularisation.cpp
    closures/Settling.cpp
    closures/SettledContacts.cpp
    closures/ResponseTime.cpp
    closures/SolidStress.cpp
    closures/Turbulence.cpp)
target_include_directories(gc_closures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_closures PUBLIC fmt::fmt PRIVATE gc_warnings)

# Collapse diagnostics on cell samples (H, L, profiles) and the rest of the
# fronts: plain C++17 too, shared by the function object and offline
# extraction.
add_library(gc_diagnostics STATIC diagnostics/ContourMetrics.cpp diagnostics/FrontRest.cpp)
target_include_directories(gc_diagnostics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_diagnostics PRIVATE gc_warnings)

if(GC_WITH_OPENFOAM)
    add_subdirectory(models)
    add_subdirectory(numerics)
    add_subdirectory(functionObjects)
    add_subdirectory(solver)
endif()
