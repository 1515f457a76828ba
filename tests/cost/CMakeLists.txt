# The hardware cost model and Table 1 (model/cost/): plain C++, one process per TEST_CASE.
add_executable(bumpsim_cost_tests main.cpp test_cost.cpp test_table1.cpp)
target_include_directories(bumpsim_cost_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_cost_tests PRIVATE bumpsim_cost bumpsim_config Catch2::Catch2)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(bumpsim_cost_tests TEST_PREFIX "cost/" PROPERTIES TIMEOUT ${timeout})
