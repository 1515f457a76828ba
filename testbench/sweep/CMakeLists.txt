# bumpsim_sweep: `bumpsim sweep` and `sweep-merge` (docs/sweeps.md): spec expansion, worker
# processes, results, merge, plots. The git revision for manifests is taken at configure time.
set(BUMPSIM_GIT_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} RESULT_VARIABLE git_result
    OUTPUT_VARIABLE git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_result EQUAL 0 AND git_revision)
    set(BUMPSIM_GIT_REVISION ${git_revision})
  endif()
endif()
add_library(bumpsim_sweep STATIC
  sweep_values.cpp sweep_spec.cpp sweep_process.cpp sweep_pool.cpp sweep_results.cpp
  sweep_run.cpp sweep_merge.cpp sweep_plot.cpp)
target_include_directories(bumpsim_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_sweep
  PUBLIC bumpsim_config CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus bumpsim_scene)  # bumpsim_scene: frame comparison
set_source_files_properties(sweep_run.cpp PROPERTIES COMPILE_DEFINITIONS
  "BUMPSIM_VERSION=\"${PROJECT_VERSION}\";BUMPSIM_GIT_REVISION=\"${BUMPSIM_GIT_REVISION}\"")
set_source_files_properties(sweep_plot.cpp PROPERTIES COMPILE_DEFINITIONS
  "BUMPSIM_PLOT_SCRIPT=\"${PROJECT_SOURCE_DIR}/traces/analysis/plot_sweep.py\"")
