# System tests: whole runs of the solver and the pipeline on small cases.
# Scripts find the solver and the CLI through PATH and the function objects
# through LD_LIBRARY_PATH.
add_test(NAME system.solver.settlingVelocity
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/settling_test.sh
        ${CMAKE_CURRENT_SOURCE_DIR}/cases/settling ${GC_TEST_CASES}/solver)
set_tests_properties(system.solver.settlingVelocity PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")

# system.solver.<name>: <script> <cases/spec> <work dir>, with the solver's
# environment; further arguments are more test properties
function(add_solver_spec_test name script spec)
    add_test(NAME system.solver.${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            ${PROJECT_SOURCE_DIR}/cases/${spec} ${GC_TEST_CASES}/solver)
    set_tests_properties(system.solver.${name} PROPERTIES
        ENVIRONMENT "${GC_SOLVER_ENV}" ${ARGN})
endfunction()
add_solver_spec_test(looseCollapseSmoke collapse_smoke_test.sh case2-loose.ini)
add_solver_spec_test(parallelMatchesSerial parallel_test.sh case2-loose.ini PROCESSORS 2)
add_solver_spec_test(remapOntoAnotherGrid remap_test.sh case2-loose.ini)
add_solver_spec_test(outerLoopConverges outer_loop_test.sh case2-loose.ini)
add_solver_spec_test(faceResidualConvergesTheStep predictor_residual_test.sh case2-loose.ini)
add_solver_spec_test(defaultIterationDampsRoundOff perturbation_test.sh case2-loose.ini)
add_solver_spec_test(denseDilatancySmoke dense_smoke_test.sh case3-dense.ini)
add_solver_spec_test(stiffOnsetKeepsTheColumn stiff_onset_test.sh case3-dense.ini)
add_solver_spec_test(preparedColumnHoldsItsFace prepared_column_test.sh case3-dense.ini)
add_solver_spec_test(gradedMeshKeepsTheColumn graded_mesh_test.sh case3-dense.ini)
add_solver_spec_test(bedAtRest bed_at_rest_test.sh static-pile.ini)
add_solver_spec_test(pileAtRest pile_at_rest_test.sh static-pile.ini)
add_test(NAME system.solver.restEndsTheRun
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rest_stop_test.sh ${PROJECT_SOURCE_DIR}/cases/static-pile.ini
        ${GC_TEST_CASES}/solver ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini)
set_tests_properties(system.solver.restEndsTheRun PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_solver_spec_test(filmStops film_stops_test.sh static-pile.ini)
add_solver_spec_test(filmFallConvergesInTheStep film_step_test.sh static-pile.ini)
add_test(NAME system.regression.looseRunout
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.regression.looseRunout PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME system.figures.fieldFigures
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.figures.fieldFigures PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME system.faults.sigtermDuringOutputs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigterm_outputs_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.faults.sigtermDuringOutputs PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME system.run.localEngine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_engine_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES})
set_tests_properties(system.run.localEngine PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME system.campaign.validateEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.campaign.validateEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME system.campaign.gridEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grid_campaign_test.sh ${GC_TEST_CASES})
set_tests_properties(system.campaign.gridEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME system.campaign.globalSensitivityEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/global_campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.campaign.globalSensitivityEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME system.campaign.calibrateEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_campaign_test.sh ${GC_REFERENCE_DATA_DIR} ${GC_TEST_CASES})
set_tests_properties(system.campaign.calibrateEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)
add_test(NAME system.campaign.timestepEndToEnd
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/timestep_campaign_test.sh ${GC_TEST_CASES})
set_tests_properties(system.campaign.timestepEndToEnd PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)

# The SLURM engine against a real single-node SLURM the test starts itself
# (skipped, exit 77, only where SLURM is not installed or not root).
add_test(NAME system.run.slurmEngine
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_engine_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES})
set_tests_properties(system.run.slurmEngine PROPERTIES
    ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2 SKIP_RETURN_CODE 77)

# collapse bench end to end on a tiny grid (no timing asserted).
add_test(NAME system.bench.bothSolversRun
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.sh ${GC_TEST_CASES})
set_tests_properties(system.bench.bothSolversRun PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}" PROCESSORS 2)

# The Launder-Sharma k-epsilon (Eqs. (5)-(6)) against the analytic decay of
# homogeneous turbulence, and its particle damping against the ODEs.
add_test(NAME system.solver.turbulenceDecay
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/turbulence_decay_test.sh
        ${PROJECT_SOURCE_DIR}/cases/case2-loose.ini ${GC_TEST_CASES}/solver)
set_tests_properties(system.solver.turbulenceDecay PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
