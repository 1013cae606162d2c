# The pipeline library (every stage and command, unit-tested) and the thin
# `collapse` executable. The sources are listed by stage, bottom first:
# common <- spec <- casegen <- run <- results <- validation <- report <-
# studies <- cli <- commands <- app; a folder includes only those before it.
add_library(gc_pipeline STATIC
    src/common/Gnuplot.cpp
    src/common/IniFile.cpp
    src/common/Process.cpp
    src/common/Suggest.cpp
    src/common/Table.cpp
    src/spec/CaseSpec.cpp
    src/spec/KeyTable.cpp
    src/spec/MeshLine.cpp
    src/casegen/CaseWriter.cpp
    src/casegen/TwoPhaseEulerFoamCase.cpp
    src/run/CaseLock.cpp
    src/run/Engine.cpp
    src/run/LocalEngine.cpp
    src/run/ProgressBoard.cpp
    src/run/RunState.cpp
    src/run/Runner.cpp
    src/run/Slurm.cpp
    src/run/SlurmEngine.cpp
    src/run/TimeDirectories.cpp
    src/run/Remap.cpp
    src/results/Extraction.cpp
    src/results/Hdf5File.cpp
    src/results/RunResults.cpp
    src/validation/Comparison.cpp
    src/validation/Experiments.cpp
    src/validation/PaperValues.cpp
    src/validation/Validation.cpp
    src/report/ClosureSeries.cpp
    src/report/FieldFigures.cpp
    src/report/FineCellsNote.cpp
    src/report/Report.cpp
    src/studies/Benchmark.cpp
    src/studies/Calibration.cpp
    src/studies/GlobalFactors.cpp
    src/studies/GridConvergence.cpp
    src/studies/MorrisScreening.cpp
    src/studies/Sensitivity.cpp
    src/studies/SobolIndices.cpp
    src/studies/TimeToSolution.cpp
    src/cli/ArgumentFiles.cpp
    src/cli/Command.cpp
    src/cli/EngineOptions.cpp
    src/cli/Interrupt.cpp
    src/cli/Options.cpp
    src/commands/bench/BenchCommand.cpp
    src/commands/campaign/CampaignCommand.cpp
    src/commands/campaign/GridCampaign.cpp
    src/commands/campaign/RefinementStudy.cpp
    src/commands/campaign/SensitivityCampaign.cpp
    src/commands/campaign/TimestepCampaign.cpp
    src/commands/campaign/GlobalSensitivityCampaign.cpp
    src/commands/campaign/CalibrationCampaign.cpp
    src/commands/closures/ClosurePlotCommand.cpp
    src/commands/closures/ClosureTableCommand.cpp
    src/commands/closures/CriticalConcentrationCommand.cpp
    src/commands/closures/ResponseTimeOptions.cpp
    src/commands/closures/TaupCommand.cpp
    src/commands/extract/ExtractCommand.cpp
    src/commands/generate/GenerateCommand.cpp
    src/commands/remap/RemapCommand.cpp
    src/commands/spec/SpecCommand.cpp
    src/commands/report/ReportCommand.cpp
    src/commands/run/RunCommand.cpp
    src/commands/validate/ValidateCommand.cpp
    src/commands/figures/FiguresCommand.cpp
    src/app/Collapse.cpp)
target_include_directories(gc_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE GC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GC_GIT_REVISION)
    set(GC_GIT_REVISION "unknown")
endif()
target_compile_definitions(gc_pipeline PRIVATE
    GC_REFERENCE_DATA_DEFAULT="${PROJECT_SOURCE_DIR}/reference-data"
    GC_CASES_DEFAULT="${PROJECT_SOURCE_DIR}/cases"
    GC_FIELD_FIGURES_SCRIPT_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/paraview/collapse_figures.py"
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
    PRIVATE hdf5::hdf5 NLopt::nlopt
    PRIVATE gc_warnings)

add_executable(collapse main.cpp)
target_link_libraries(collapse PRIVATE gc_pipeline gc_warnings)
