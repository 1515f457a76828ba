# libFuzzer harnesses, one per reader and one on the rotation and illumination cores
# (tests/fuzz/README.md). With -DBUMPSIM_FUZZ=ON (clang) they are libFuzzer programs, run by
# run_fuzzers.sh; in the normal (and sanitizer) build each is a CTest test, fuzz.replay.NAME,
# that runs its seed corpus and its saved findings (regressions/NAME/) once (replay_main.cpp).
set(src ${PROJECT_SOURCE_DIR})
set(seeds_fuzz_toml_text ${src}/scenes/*.toml ${src}/scenes/builtin/*.toml ${src}/docs/configs/*.toml
  ${src}/docs/sweeps/*.toml ${src}/tests/golden/*.toml)
set(seeds_fuzz_config_file ${src}/docs/configs/*.toml ${src}/tests/golden/*.toml)
set(seeds_fuzz_scene_file ${src}/scenes/*.toml ${src}/scenes/builtin/*.toml)
set(seeds_fuzz_sweep_spec ${src}/docs/sweeps/*.toml)
set(seeds_fuzz_obj ${src}/tests/fuzz/seeds/*.objmtl)  # OBJ, "%%MTL%%", MTL (fuzz_obj.cpp)
set(seeds_fuzz_gltf ${src}/tests/fuzz/seeds/*.gltf ${src}/tests/fuzz/seeds/*.glb)
set(seeds_fuzz_fragment_record ${src}/tests/fuzz/seeds/*.bumpfrag)
set(seeds_fuzz_csv ${src}/tests/regression/*.csv)
set(seeds_fuzz_cores ${src}/tests/fuzz/seeds/*.bin)
set(fuzz_harnesses  # harness:the library it reads through
  fuzz_toml_text:bumpsim_config
  fuzz_config_file:bumpsim_run
  fuzz_scene_file:bumpsim_run
  fuzz_sweep_spec:bumpsim_sweep_check
  fuzz_obj:bumpsim_scene
  fuzz_gltf:bumpsim_scene
  fuzz_fragment_record:bumpsim_traces
  fuzz_csv:bumpsim_unit
  fuzz_cores:bumpsim_model
)
set(fuzz_targets)
foreach(entry ${fuzz_harnesses})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 harness)
  list(GET parts 1 library)
  file(GLOB seeds CONFIGURE_DEPENDS ${seeds_${harness}})
  file(GLOB findings CONFIGURE_DEPENDS ${src}/tests/fuzz/regressions/${harness}/*)
  # sc_main_stub.cpp: libsystemc.so refers to sc_main (main is libFuzzer's or replay_main's).
  if(BUMPSIM_FUZZ)
    add_executable(${harness} ${harness}.cpp ${src}/testbench/sc_main_stub.cpp)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${harness} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    # The seed files, one path a line, for run_fuzzers.sh.
    list(JOIN seeds "\n" seed_lines)
    file(WRITE ${PROJECT_BINARY_DIR}/fuzz/${harness}.seeds "${seed_lines}\n")
  else()
    add_executable(${harness} ${harness}.cpp replay_main.cpp ${src}/testbench/sc_main_stub.cpp)
    add_test(NAME fuzz.replay.${harness} COMMAND ${harness} ${seeds} ${findings})
    bumpsim_test_timeout(timeout 120)
    set_tests_properties(fuzz.replay.${harness} PROPERTIES TIMEOUT ${timeout} LABELS fuzz)
  endif()
  target_include_directories(${harness} PRIVATE ${src})
  target_link_libraries(${harness} PRIVATE ${library} PkgConfig::SYSTEMC)
  list(APPEND fuzz_targets ${harness})
endforeach()
add_custom_target(fuzzers DEPENDS ${fuzz_targets})
