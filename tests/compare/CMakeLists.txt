# tests/compare: the presets (in process) and `bumpsim compare` / `run --preset` end to end (the
# executable as a child process: both sides in one simulation must equal two separate runs).
add_executable(bumpsim_compare_tests test_presets.cpp test_compare_command.cpp test_bench_accuracy.cpp
  ${PROJECT_SOURCE_DIR}/testbench/sc_main_stub.cpp)
target_include_directories(bumpsim_compare_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_compare_tests PRIVATE bumpsim_run bumpsim_test_support Catch2::Catch2)
target_compile_definitions(bumpsim_compare_tests PRIVATE BUMPSIM_EXE="$<TARGET_FILE:bumpsim>")
add_dependencies(bumpsim_compare_tests bumpsim)
bumpsim_test_timeout(timeout 120)
catch_discover_tests(bumpsim_compare_tests TEST_PREFIX "compare/" PROPERTIES TIMEOUT ${timeout})
