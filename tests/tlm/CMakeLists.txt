# SystemC/TLM-2.0 tests: modules through their sockets, whole frames with closed-form answers.
# One executable with its own sc_main (main.cpp); each TEST_CASE runs in its own process,
# because SystemC elaborates once per process.
add_executable(bumpsim_tlm_tests
  main.cpp
  test_scenes.cpp
  test_modules.cpp
  test_frames.cpp
  test_twist.cpp        # E7 twist: interpolation and the BVF correction
  test_ideal.cpp        # raster.vectors = per-fragment (the ideal preset), light.viewer
  test_timing.cpp       # finite FIFOs and outstanding requests against closed forms
  test_cycle_reference.cpp  # LT against the cycle-stepped reference
  test_run_command.cpp  # bumpsim run / config --dump as child processes
  test_light_maps.cpp   # memory.light_maps of the imem and visa designs
  test_skips.cpp        # work a scene does not need: objects without bump maps, the hierarchical depth test
  test_sample.cpp       # sampled frames (sim.sample): the draw, the estimator, a sampled pipeline
  test_preshaded.cpp    # a frame shaded before the simulation times as the normal run
  test_batch_shading.cpp  # the illumination of a batch as lane arrays against the per-fragment form
)
target_include_directories(bumpsim_tlm_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_tlm_tests PRIVATE bumpsim_tlm bumpsim_run Catch2::Catch2)
target_compile_definitions(bumpsim_tlm_tests PRIVATE BUMPSIM_EXE="$<TARGET_FILE:bumpsim>")
add_dependencies(bumpsim_tlm_tests bumpsim)
bumpsim_test_timeout(timeout 120)
catch_discover_tests(bumpsim_tlm_tests TEST_PREFIX "tlm/" PROPERTIES TIMEOUT ${timeout})
# Traces: --vcd, --perfetto, --stl end to end, and the tap in process (docs/traces.md).
target_sources(bumpsim_tlm_tests PRIVATE test_traces.cpp)
target_link_libraries(bumpsim_tlm_tests PRIVATE bumpsim_test_support)
# Fragment CSV, fragment records and bumpsim replay (docs/replay.md).
target_sources(bumpsim_tlm_tests PRIVATE test_replay.cpp)
# The progress line of run, compare and replay (testbench/frame_progress.h).
target_sources(bumpsim_tlm_tests PRIVATE test_progress.cpp)
