# The pipeline library (every stage and command, unit-tested) and the thin
# `collapse` executable.
add_library(gc_pipeline STATIC
    src/cli/Command.cpp
    src/cli/Commands.cpp
    src/cli/EngineOptions.cpp
    src/cli/Interrupt.cpp
    src/cli/Options.cpp
    src/commands/bench/Bench.cpp
    src/commands/campaign/Campaign.cpp
    src/commands/campaign/GridCampaign.cpp
    src/commands/campaign/SensitivityCampaign.cpp
    src/commands/closures/Cr.cpp
    src/commands/closures/Plot.cpp
    src/commands/closures/ResponseTimeOptions.cpp
    src/commands/closures/Table.cpp
    src/commands/closures/Taup.cpp
    src/commands/extract/Extract.cpp
    src/commands/generate/Generate.cpp
    src/commands/report/Report.cpp
    src/commands/run/Run.cpp
    src/commands/validate/Validate.cpp
    src/core/Benchmark.cpp
    src/core/CaseSpec.cpp
    src/core/CaseWriter.cpp
    src/core/Engine.cpp
    src/core/EulerCase.cpp
    src/core/ClosureSeries.cpp
    src/core/Comparison.cpp
    src/core/Extraction.cpp
    src/core/Gnuplot.cpp
    src/core/GridConvergence.cpp
    src/core/Hdf5File.cpp
    src/core/IniFile.cpp
    src/core/LocalEngine.cpp
    src/core/PaperValues.cpp
    src/core/Process.cpp
    src/core/ReferenceData.cpp
    src/core/Report.cpp
    src/core/RunResults.cpp
    src/core/RunState.cpp
    src/core/Sensitivity.cpp
    src/core/Slurm.cpp
    src/core/SlurmEngine.cpp
    src/core/Suggest.cpp
    src/core/Table.cpp
    src/core/Validation.cpp)
target_include_directories(gc_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE GC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GC_GIT_REVISION)
    set(GC_GIT_REVISION "unknown")
endif()
target_compile_definitions(gc_pipeline PRIVATE
    GC_REFERENCE_DATA_DEFAULT="${PROJECT_SOURCE_DIR}/reference-data"
    GC_CASES_DEFAULT="${PROJECT_SOURCE_DIR}/cases"
    GC_GIT_REVISION="${GC_GIT_REVISION}")
if(GC_WITH_OPENFOAM)
    # Built together: generated cases load this build's function objects by
    # absolute path (dlopen does not search RUNPATH), and `collapse run`
    # starts this build's solver.
    target_compile_definitions(gc_pipeline PRIVATE
        GC_SOLVER_DEFAULT="$<TARGET_FILE:granularTwoPhaseFoam>"
        GC_FUNCTION_OBJECTS_DEFAULT="$<TARGET_FILE:granularCollapseFunctionObjects>")
endif()
target_link_libraries(gc_pipeline
    PUBLIC gc_closures gc_diagnostics fmt::fmt Boost::program_options Threads::Threads
    PRIVATE hdf5::hdf5
    PRIVATE gc_warnings)

add_executable(collapse main.cpp)
target_link_libraries(collapse PRIVATE gc_pipeline gc_warnings)
