# Helpers shared by the test suites (scratch directories, small files).
add_library(bumpsim_test_support STATIC scratch_files.cpp
  child_process.cpp)  # run_command_line: the bumpsim executable as a child (compare, golden)
target_include_directories(bumpsim_test_support PUBLIC ${PROJECT_SOURCE_DIR})
