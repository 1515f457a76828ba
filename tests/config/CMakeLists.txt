# tests/config: the parameter registry (testbench/config/parameters.h), no SystemC.
add_executable(test_config
  test_parameters.cpp
  test_config_file.cpp
  config_test_support.cpp
)
target_link_libraries(test_config PRIVATE bumpsim_config Catch2::Catch2)
bumpsim_test_timeout(timeout 60)
catch_discover_tests(test_config PROPERTIES TIMEOUT ${timeout})
