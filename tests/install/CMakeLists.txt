# tests/install: `cmake --install` into a scratch prefix inside the build tree, then
# examples/embed configured, built and run against the installed package (find_package(bumpsim)).
add_test(NAME install/embed_example
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/embed
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DEXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"  # the sanitizer build's runtime (./setup.sh sanitize)
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_example.cmake)
bumpsim_test_timeout(timeout 600)
set_tests_properties(install/embed_example PROPERTIES TIMEOUT ${timeout})
