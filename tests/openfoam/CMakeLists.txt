# OpenFOAM model tests: our libraries against Debian's OpenFOAM, on cases
# that blockMesh builds in the build tree.

foreach(mesh column bed)
    add_test(NAME openfoam.blockMesh.${mesh}
        COMMAND sh -c "rm -rf '${GC_TEST_CASES}/${mesh}' && mkdir -p '${GC_TEST_CASES}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/cases/${mesh}' '${GC_TEST_CASES}/' && blockMesh -case '${GC_TEST_CASES}/${mesh}' > '${GC_TEST_CASES}/${mesh}.blockMesh.log' 2>&1 || { cat '${GC_TEST_CASES}/${mesh}.blockMesh.log'; exit 1; }")
    set_tests_properties(openfoam.blockMesh.${mesh} PROPERTIES
        ENVIRONMENT "${GC_OPENFOAM_ENV}" FIXTURES_SETUP testMeshes)
endforeach()

add_executable(openfoam_tests ParticleResponseTimeTest.cpp GranularPropertiesTest.cpp
    GranularRheologyTest.cpp ComponentSolveTest.cpp FluxMemoryTest.cpp PackingCompressionTest.cpp
    PackingPimpleControlTest.cpp PackingChangeTest.cpp
    OpenFOAMTestMain.cpp)
target_link_libraries(openfoam_tests PRIVATE granularCollapseModels granularCollapseNumerics GTest::gtest)
target_compile_definitions(openfoam_tests PRIVATE GC_TEST_CASES="${GC_TEST_CASES}")
# libOpenFOAM reads etc/controlDict while it loads, before main(): the test
# binary needs WM_PROJECT_DIR for test discovery too, hence a launcher.
set_target_properties(openfoam_tests PROPERTIES
    CROSSCOMPILING_EMULATOR "env;${GC_OPENFOAM_ENV}")
gtest_discover_tests(openfoam_tests TEST_PREFIX "openfoam."
    DISCOVERY_MODE PRE_TEST
    PROPERTIES FIXTURES_REQUIRED testMeshes)

# collapseDiagnostics through OpenFOAM's own postProcess, serial and on 2 MPI
# ranks, against hand-computed values; the plugin is found by dlopen through
# LD_LIBRARY_PATH, as a user's case would find it.
add_test(NAME openfoam.prepare.tank
    COMMAND sh -c "rm -rf '${GC_TEST_CASES}/tank' && mkdir -p '${GC_TEST_CASES}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/cases/tank' '${GC_TEST_CASES}/' && cd '${GC_TEST_CASES}/tank' && blockMesh > log.blockMesh 2>&1 && setFields > log.setFields 2>&1 || { cat log.*; exit 1; }")
set_tests_properties(openfoam.prepare.tank PROPERTIES
    ENVIRONMENT "${GC_OPENFOAM_ENV}" FIXTURES_SETUP tankCase)
foreach(ranks 1 2)
    add_test(NAME openfoam.collapseDiagnostics.ranks${ranks}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics_test.sh ${GC_TEST_CASES}/tank ${ranks})
    set_tests_properties(openfoam.collapseDiagnostics.ranks${ranks} PROPERTIES
        ENVIRONMENT "${GC_OPENFOAM_ENV};LD_LIBRARY_PATH=$<TARGET_FILE_DIR:granularCollapseFunctionObjects>"
        FIXTURES_REQUIRED tankCase RESOURCE_LOCK tankCase)
endforeach()
