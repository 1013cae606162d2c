find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests, one executable per library.
add_executable(closures_tests
    unit/closures/ParametersTest.cpp
    unit/closures/ResponseTimeTest.cpp
    unit/closures/SettledContactsTest.cpp
    unit/closures/SettlingTest.cpp
    unit/closures/SolidStressTest.cpp
    unit/closures/TurbulenceTest.cpp)
target_link_libraries(closures_tests PRIVATE gc_closures GTest::gtest_main gc_warnings)
gtest_discover_tests(closures_tests TEST_PREFIX "closures.")

add_executable(diagnostics_tests unit/diagnostics/ContourMetricsTest.cpp
    unit/diagnostics/FrontRestTest.cpp)
target_link_libraries(diagnostics_tests PRIVATE gc_diagnostics GTest::gtest_main gc_warnings)
gtest_discover_tests(diagnostics_tests TEST_PREFIX "diagnostics.")

set(GC_REFERENCE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/reference-data/rondon2011"
    CACHE PATH "digitized Rondon et al. (2011) data used by the tests")
file(GLOB GC_TOOLS_UNIT_TESTS CONFIGURE_DEPENDS unit/tools/*Test.cpp)
add_executable(tools_tests ${GC_TOOLS_UNIT_TESTS})
target_link_libraries(tools_tests PRIVATE gc_pipeline GTest::gtest_main gc_warnings)
target_include_directories(tools_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit/tools)
target_compile_definitions(tools_tests PRIVATE
    GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GC_REFERENCE_DATA_DIR="${GC_REFERENCE_DATA_DIR}")
gtest_discover_tests(tools_tests TEST_PREFIX "tools.")
# The pipeline's folders are its stages: each includes only those below it.
add_test(NAME tools.layering
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit/tools/layering_test.sh ${PROJECT_SOURCE_DIR}/tools/src)

# scripts/validate sees a layout given inside an @FILE.
add_test(NAME scripts.setsLayout
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/unit/scripts/sets_layout_test.sh ${PROJECT_SOURCE_DIR}/scripts)

# The command line: subcommands, their output and their errors.
add_executable(cli_tests cli/CliTest.cpp)
target_link_libraries(cli_tests PRIVATE gc_pipeline GTest::gtest_main gc_warnings)
target_compile_definitions(cli_tests PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cli_tests TEST_PREFIX "cli.")

if(GC_WITH_OPENFOAM)
    # Where the OpenFOAM, CLI and system tests build their cases, and the
    # environment that finds the solver, the CLI and the function objects.
    set(GC_TEST_CASES ${CMAKE_CURRENT_BINARY_DIR}/cases)
    set(GC_OPENFOAM_ENV "WM_PROJECT_DIR=${GC_WM_PROJECT_DIR}")
    set(GC_SOLVER_ENV
        "${GC_OPENFOAM_ENV}"
        "PATH=$<TARGET_FILE_DIR:granularTwoPhaseFoam>:$<TARGET_FILE_DIR:collapse>:$ENV{PATH}"
        "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:granularCollapseFunctionObjects>")
    add_subdirectory(openfoam)
    add_subdirectory(cli)
    add_subdirectory(system)
endif()
