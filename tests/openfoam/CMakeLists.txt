# OpenFOAM integration tests: our libraries against Debian's OpenFOAM, on
# cases that blockMesh builds in the build tree.
set(GC_TEST_CASES ${CMAKE_CURRENT_BINARY_DIR}/cases)
set(GC_OPENFOAM_ENV "WM_PROJECT_DIR=${GC_WM_PROJECT_DIR}")

foreach(mesh column bed)
    add_test(NAME openfoam.blockMesh.${mesh}
        COMMAND sh -c "rm -rf '${GC_TEST_CASES}/${mesh}' && mkdir -p '${GC_TEST_CASES}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/cases/${mesh}' '${GC_TEST_CASES}/' && blockMesh -case '${GC_TEST_CASES}/${mesh}' > '${GC_TEST_CASES}/${mesh}.blockMesh.log' 2>&1 || { cat '${GC_TEST_CASES}/${mesh}.blockMesh.log'; exit 1; }")
    set_tests_properties(openfoam.blockMesh.${mesh} PROPERTIES
        ENVIRONMENT "${GC_OPENFOAM_ENV}" FIXTURES_SETUP testMeshes)
endforeach()

# componentSolve.C is the solver application's own: compiled in here too
set(GC_SOLVER_SOURCE_DIR ${PROJECT_SOURCE_DIR}/solverlib/solver/granularTwoPhaseFoam)
add_executable(openfoam_tests ParticleResponseTimeTest.cpp GranularPropertiesTest.cpp
    GranularRheologyTest.cpp ComponentSolveTest.cpp PackingCompressionTest.cpp OpenFOAMTestMain.cpp
    ${GC_SOLVER_SOURCE_DIR}/componentSolve.C ${GC_SOLVER_SOURCE_DIR}/packingCompression.C)
target_include_directories(openfoam_tests PRIVATE ${GC_SOLVER_SOURCE_DIR})
target_link_libraries(openfoam_tests PRIVATE granularCollapseModels GTest::gtest)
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

# The solver on small cases: analytic settling, and a coarse Case 2 smoke
# test with divergence detection. Scripts find the solver through PATH and
# the function objects through LD_LIBRARY_PATH.
set(GC_SOLVER_ENV
    "${GC_OPENFOAM_ENV}"
    "PATH=$<TARGET_FILE_DIR:granularTwoPhaseFoam>:$<TARGET_FILE_DIR:collapse>:$ENV{PATH}"
    "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:granularCollapseFunctionObjects>")
add_test(NAME openfoam.solver.settlingVelocity
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/settling_test.sh
        ${CMAKE_CURRENT_SOURCE_DIR}/cases/settling ${GC_TEST_CASES}/solver)
set_tests_properties(openfoam.solver.settlingVelocity PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")

# openfoam.solver.<name>: <script> <cases/spec> <work dir>, with the solver's
# environment; further arguments are more test properties
function(add_solver_spec_test name script spec)
    add_test(NAME openfoam.solver.${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            ${PROJECT_SOURCE_DIR}/cases/${spec} ${GC_TEST_CASES}/solver)
    set_tests_properties(openfoam.solver.${name} PROPERTIES
        ENVIRONMENT "${GC_SOLVER_ENV}" ${ARGN})
endfunction()
add_solver_spec_test(looseCollapseSmoke collapse_smoke_test.sh case2-loose.ini)
add_solver_spec_test(parallelMatchesSerial parallel_test.sh case2-loose.ini PROCESSORS 2)
add_solver_spec_test(outerLoopConverges outer_loop_test.sh case2-loose.ini)
add_solver_spec_test(denseDilatancySmoke dense_smoke_test.sh case3-dense.ini)
add_solver_spec_test(bedAtRest bed_at_rest_test.sh static-pile.ini)
add_solver_spec_test(pileAtRest pile_at_rest_test.sh static-pile.ini)
add_solver_spec_test(filmStops film_stops_test.sh static-pile.ini)
add_test(NAME openfoam.generate.dictionariesParse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/generated_case_test.sh ${PROJECT_SOURCE_DIR}/cases ${GC_TEST_CASES})
set_tests_properties(openfoam.generate.dictionariesParse PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME openfoam.generate.fuzzedCasesParse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzzed_cases_test.sh $<TARGET_FILE:tools_tests> ${GC_TEST_CASES})
set_tests_properties(openfoam.generate.fuzzedCasesParse PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME openfoam.regression.looseRunout
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.regression.looseRunout PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME openfoam.figures.fieldFigures
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.figures.fieldFigures PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME openfoam.faults.sigtermDuringOutputs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigterm_outputs_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.faults.sigtermDuringOutputs PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME openfoam.run.localEngine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_engine_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES})
set_tests_properties(openfoam.run.localEngine PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME openfoam.campaign.validateEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.campaign.validateEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME openfoam.campaign.gridEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grid_campaign_test.sh ${GC_TEST_CASES})
set_tests_properties(openfoam.campaign.gridEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME openfoam.campaign.globalSensitivityEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/global_campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.campaign.globalSensitivityEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME openfoam.campaign.calibrateEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(openfoam.campaign.calibrateEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME openfoam.campaign.timestepEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/timestep_campaign_test.sh ${GC_TEST_CASES})
set_tests_properties(openfoam.campaign.timestepEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)

# The SLURM engine against a real single-node SLURM the test starts itself
# (skipped, exit 77, only where SLURM is not installed or not root).
add_test(NAME openfoam.run.slurmEngine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_engine_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES})
set_tests_properties(openfoam.run.slurmEngine PROPERTIES
    ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2 SKIP_RETURN_CODE 77)

# collapse bench end to end on a tiny grid (no timing asserted).
add_test(NAME openfoam.bench.bothSolversRun
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.sh ${GC_TEST_CASES})
set_tests_properties(openfoam.bench.bothSolversRun PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)

# The Launder-Sharma k-epsilon (Eqs. (5)-(6)) against the analytic decay of
# homogeneous turbulence, and its particle damping against the ODEs.
add_test(NAME openfoam.solver.turbulenceDecay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/turbulence_decay_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES}/solver)
set_tests_properties(openfoam.solver.turbulenceDecay PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
