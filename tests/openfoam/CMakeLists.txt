# OpenFOAM integration tests: our libraries against Debian's OpenFOAM, on
# cases that blockMesh builds in the build tree.
set(GC_TEST_CASES ${CMAKE_CURRENT_BINARY_DIR}/cases)
set(GC_OPENFOAM_ENV "WM_PROJECT_DIR=${GC_WM_PROJECT_DIR}")

add_test(NAME openfoam.blockMesh.column
    COMMAND sh -c "rm -rf '${GC_TEST_CASES}/column' && mkdir -p '${GC_TEST_CASES}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/cases/column' '${GC_TEST_CASES}/' && blockMesh -case '${GC_TEST_CASES}/column' > '${GC_TEST_CASES}/column.blockMesh.log' 2>&1 || { cat '${GC_TEST_CASES}/column.blockMesh.log'; exit 1; }")
set_tests_properties(openfoam.blockMesh.column PROPERTIES
    ENVIRONMENT "${GC_OPENFOAM_ENV}" FIXTURES_SETUP columnMesh)

add_executable(openfoam_tests ParticleResponseTimeTest.cpp GranularPropertiesTest.cpp OpenFOAMTestMain.cpp)
target_link_libraries(openfoam_tests PRIVATE granularCollapseModels GTest::gtest)
target_compile_definitions(openfoam_tests PRIVATE GC_TEST_CASES="${GC_TEST_CASES}")
# libOpenFOAM reads etc/controlDict while it loads, before main(): the test
# binary needs WM_PROJECT_DIR for test discovery too, hence a launcher.
set_target_properties(openfoam_tests PROPERTIES
    CROSSCOMPILING_EMULATOR "env;${GC_OPENFOAM_ENV}")
gtest_discover_tests(openfoam_tests TEST_PREFIX "openfoam."
    DISCOVERY_MODE PRE_TEST
    PROPERTIES FIXTURES_REQUIRED columnMesh)
