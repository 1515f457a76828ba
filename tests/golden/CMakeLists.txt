# Golden images: every built-in scene rendered by `bumpsim run --config golden.toml` (reduced
# size) and compared with tests/golden/<scene>.png through OpenImageIO, PSNR bound in
# test_golden.cpp. One CTest per built-in scene (registered from scene_names() at start-up), so a
# new built-in without a golden image fails. Regenerate with tests/golden/update.sh.
add_executable(bumpsim_golden_tests test_golden.cpp ${PROJECT_SOURCE_DIR}/testbench/sc_main_stub.cpp)
target_include_directories(bumpsim_golden_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_golden_tests PRIVATE bumpsim_run bumpsim_test_support Catch2::Catch2)
target_compile_definitions(bumpsim_golden_tests PRIVATE
  BUMPSIM_EXE="$<TARGET_FILE:bumpsim>" GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(bumpsim_golden_tests bumpsim)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(bumpsim_golden_tests TEST_PREFIX "golden/" PROPERTIES TIMEOUT ${timeout})
