find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(closures_tests
    closures/ParametersTest.cpp
    closures/ResponseTimeTest.cpp
    closures/SettledContactsTest.cpp
    closures/SettlingTest.cpp
    closures/SolidStressTest.cpp
    closures/TurbulenceTest.cpp)
target_link_libraries(closures_tests PRIVATE gc_closures GTest::gtest_main gc_warnings)
gtest_discover_tests(closures_tests TEST_PREFIX "closures.")

add_executable(diagnostics_tests diagnostics/ContourMetricsTest.cpp)
target_link_libraries(diagnostics_tests PRIVATE gc_diagnostics GTest::gtest_main gc_warnings)
gtest_discover_tests(diagnostics_tests TEST_PREFIX "diagnostics.")

set(GC_REFERENCE_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/reference-data/rondon2011"
    CACHE PATH "digitized Rondon et al. (2011) data used by the tests")
add_executable(tools_tests tools/CaseSpecTest.cpp tools/CliTest.cpp tools/ComparisonTest.cpp
    tools/ExtractionTest.cpp tools/ExperimentsTest.cpp tools/ReportTest.cpp
    tools/GridConvergenceTest.cpp tools/SensitivityTest.cpp tools/SlurmTest.cpp tools/ValidationTest.cpp tools/BenchmarkTest.cpp
    tools/TimeDirectoriesTest.cpp tools/ProgressBoardTest.cpp tools/AtomicWriteTest.cpp tools/CaseLockTest.cpp tools/SpecFuzzTest.cpp
    tools/GnuplotTest.cpp tools/GlobalSensitivityTest.cpp)
target_link_libraries(tools_tests PRIVATE gc_pipeline GTest::gtest_main gc_warnings)
target_include_directories(tools_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_compile_definitions(tools_tests PRIVATE
    GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GC_REFERENCE_DATA_DIR="${GC_REFERENCE_DATA_DIR}")
gtest_discover_tests(tools_tests TEST_PREFIX "tools.")
# The pipeline's folders are its stages: each includes only those below it.
add_test(NAME tools.layering
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/layering_test.sh ${PROJECT_SOURCE_DIR}/tools/src)

if(GC_WITH_OPENFOAM)
    add_subdirectory(openfoam)
endif()
