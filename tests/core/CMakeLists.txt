# Numeric core tests: polar vectors, fixed point, ROM tables, rotation and illumination
# algorithms, op counts, stability over the whole sphere. Plain C++ (no SystemC).
# One executable; catch_discover_tests registers each TEST_CASE as its own ctest test, so the
# per-width stability cases run in parallel under `ctest -j`.
add_executable(bumpsim_core_tests
  main.cpp
  test_support.cpp
  table_specs.cpp
  stability_bounds.cpp
  test_fixed_point.cpp
  test_polar.cpp
  test_tables.cpp
  test_datapath.cpp
  test_rotation.cpp
  test_illumination.cpp
  test_designs.cpp
  test_counts.cpp
  test_batch.cpp
  test_bit_accuracy.cpp
  test_stability.cpp
)
target_include_directories(bumpsim_core_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bumpsim_core_tests PRIVATE bumpsim_model Catch2::Catch2)
bumpsim_test_timeout(timeout 120)
catch_discover_tests(bumpsim_core_tests TEST_PREFIX "core/" PROPERTIES TIMEOUT ${timeout})
