# The units on their own (testbench/unit): the numerical stress test's families, checks and
# percentile, and its determinism over thread counts.
add_executable(bumpsim_unit_tests main.cpp test_stress.cpp)
target_include_directories(bumpsim_unit_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_unit_tests PRIVATE bumpsim_unit Catch2::Catch2)
bumpsim_test_timeout(timeout 120)
catch_discover_tests(bumpsim_unit_tests TEST_PREFIX "unit/" PROPERTIES TIMEOUT ${timeout})
