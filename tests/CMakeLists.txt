find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(closures_tests
    closures/ParametersTest.cpp
    closures/ResponseTimeTest.cpp
    closures/SettlingTest.cpp
    closures/SolidStressTest.cpp)
target_link_libraries(closures_tests PRIVATE gc_closures GTest::gtest_main gc_warnings)
gtest_discover_tests(closures_tests TEST_PREFIX "closures.")

add_executable(diagnostics_tests diagnostics/ContourMetricsTest.cpp)
target_link_libraries(diagnostics_tests PRIVATE gc_diagnostics GTest::gtest_main gc_warnings)
gtest_discover_tests(diagnostics_tests TEST_PREFIX "diagnostics.")

add_executable(tools_tests tools/CliTest.cpp)
target_link_libraries(tools_tests PRIVATE gc_pipeline GTest::gtest_main gc_warnings)
gtest_discover_tests(tools_tests TEST_PREFIX "tools.")

if(GC_WITH_OPENFOAM)
    add_subdirectory(openfoam)
endif()
