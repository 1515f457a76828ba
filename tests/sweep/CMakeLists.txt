# tests/sweep: `bumpsim sweep` and `sweep-merge` (testbench/sweep_*). The runner is tested with a
# fake worker (fake_worker.cpp) that takes `bumpsim run`'s command line and writes a tiny
# frame and report in milliseconds; so no test here depends on the pipeline.
add_executable(sweep_fake_worker fake_worker.cpp)
target_link_libraries(sweep_fake_worker PRIVATE bumpsim_png nlohmann_json::nlohmann_json)

# Spec expansion and shards: no processes, no images. --as-needed keeps OpenImageIO's ~260
# shared libraries (0.5 s of loading per test process) out of this one.
add_executable(test_sweep_spec main.cpp sweep_test_files.cpp test_sweep_spec.cpp test_sweep_shard.cpp)
target_link_libraries(test_sweep_spec PRIVATE bumpsim_test_support bumpsim_sweep Catch2::Catch2)
target_link_options(test_sweep_spec PRIVATE -Wl,--as-needed)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_sweep_spec TEST_PREFIX "sweep/" PROPERTIES TIMEOUT ${timeout})

# The runner, merge and command line, with the fake worker and the real bumpsim.
add_executable(test_sweep
  main.cpp
  sweep_test_files.cpp
  sweep_test_support.cpp
  test_sweep_run.cpp
  test_sweep_merge.cpp
  test_sweep_cli.cpp
)
target_link_libraries(test_sweep PRIVATE bumpsim_test_support bumpsim_sweep Catch2::Catch2)
target_compile_definitions(test_sweep PRIVATE
  FAKE_WORKER="$<TARGET_FILE:sweep_fake_worker>" BUMPSIM_EXE="$<TARGET_FILE:bumpsim>"
  BUMPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_sweep sweep_fake_worker bumpsim)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_sweep TEST_PREFIX "sweep/" PROPERTIES TIMEOUT ${timeout})

# The plot script on a fixed results.csv (Debian's python3-matplotlib and python3-numpy).
add_test(NAME sweep/plot_script
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_sweep.py
          ${PROJECT_SOURCE_DIR}/traces/analysis/plot_sweep.py ${CMAKE_CURRENT_BINARY_DIR}/plot_script)
bumpsim_test_timeout(timeout 60)
set_tests_properties(sweep/plot_script PROPERTIES TIMEOUT ${timeout})

# The documented Slurm job array (docs/sweeps.md) on a one-node Slurm started on localhost:
# munged, slurmctld and slurmd from Debian's slurm-wlm and munge (setup.sh installs them), a
# generated configuration in a scratch directory, the merged result checked against a local
# sweep. Skipped (exit 77, the reason in the test's output) when the packages are missing.
add_test(NAME sweep/slurm_job_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_job_array.sh $<TARGET_FILE:bumpsim>
          ${CMAKE_CURRENT_BINARY_DIR}/slurm_job_array)
bumpsim_test_timeout(timeout 300)
set_tests_properties(sweep/slurm_job_array PROPERTIES TIMEOUT ${timeout} SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
