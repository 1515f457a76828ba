# The testbench around the SystemC pipeline: the bumpsim executable (main and its commands),
# the frame run and its report; configuration, scenes, unit commands and sweeps by folder.
add_subdirectory(config)  # parameter registry, TOML files, presets, atomic output files
add_subdirectory(scene)   # built-in scenes, scene and model files, images, image comparison
add_subdirectory(unit)    # the units on their own: CSV in, op counts, the evaluation
add_subdirectory(sweep)   # bumpsim sweep / sweep-merge

# bumpsim_run: `bumpsim run` and `config --dump` around the SystemC pipeline: the run
# parameters, one frame run, the report, the trace files and per-fragment outputs of a run.
add_library(bumpsim_run STATIC
  pipeline_parameters.cpp  # the run's parameters
  frame_run.cpp            # one frame through the pipeline, its files
  report.cpp               # report.json and the text summary
  trace_outputs.cpp        # --vcd, --perfetto, --stl of a run (docs/traces.md)
  fragment_capture.cpp     # --fragments-csv, --record-fragments of a run (docs/replay.md)
  frame_progress.cpp       # progress line of run, compare, replay on a terminal
  cost_stats.cpp           # cost.* parameters and report.json's cost section
  error_decomposition.cpp  # the error taken apart: compare --decompose, bench accuracy
)
target_include_directories(bumpsim_run PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)  # frame_progress: a host thread
target_link_libraries(bumpsim_run PRIVATE Threads::Threads)
target_link_libraries(bumpsim_run
  PUBLIC bumpsim_tlm bumpsim_traces bumpsim_config bumpsim_scene bumpsim_cost nlohmann_json::nlohmann_json)

# The bumpsim executable: main and its commands. sc_main_stub.cpp: libsystemc wants an
# sc_main; the executables have their own main().
add_executable(bumpsim
  main.cpp
  eval_command.cpp       # bumpsim eval, the default job
  rotate_command.cpp     # bumpsim rotate
  shade_command.cpp      # bumpsim shade
  tables_command.cpp     # bumpsim tables ($readmemh export)
  run_command.cpp        # bumpsim run, config --dump
  compare_command.cpp    # bumpsim compare (docs/compare.md)
  replay_command.cpp     # bumpsim replay (docs/replay.md)
  sweep_command.cpp      # bumpsim sweep, sweep-merge (docs/sweeps.md)
  bench_command.cpp      # bumpsim bench (speed), on demand
  cost_command.cpp       # bumpsim cost (docs/cost_model.md)
  bench_timing.cpp       # bumpsim bench timing: LT against the cycle-stepped reference
  bench_skips.cpp        # bumpsim bench skips: what skipped work saves
  bench_support.cpp      # child runs the benchmarks time
  bench_accuracy.cpp     # bumpsim bench accuracy: error against run time and cost
  bench_sample.cpp       # bumpsim bench sample: sampled frames against the whole frame
  stress_command.cpp     # bumpsim stress: numerical stress of the units, on demand
  sc_main_stub.cpp
)
set_target_properties(bumpsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The sweep's check of a spec's settings against the run's parameters (bumpsim sweep and its fuzzer).
add_library(bumpsim_sweep_check STATIC sweep_check.cpp)
target_include_directories(bumpsim_sweep_check PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_sweep_check PUBLIC bumpsim_run bumpsim_sweep)
target_link_libraries(bumpsim PRIVATE bumpsim_run bumpsim_unit bumpsim_sweep bumpsim_sweep_check bumpsim_tables
  CLI11::CLI11 nlohmann_json::nlohmann_json)

