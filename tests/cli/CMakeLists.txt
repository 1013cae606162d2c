# The generated dictionaries, read back by OpenFOAM's own foamDictionary.
add_test(NAME cli.generate.dictionariesParse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/generated_case_test.sh ${PROJECT_SOURCE_DIR}/cases ${GC_TEST_CASES})
set_tests_properties(cli.generate.dictionariesParse PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
add_test(NAME cli.generate.fuzzedCasesParse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzzed_cases_test.sh $<TARGET_FILE:tools_tests> ${GC_TEST_CASES})
set_tests_properties(cli.generate.fuzzedCasesParse PROPERTIES ENVIRONMENT "${GC_SOLVER_ENV}")
