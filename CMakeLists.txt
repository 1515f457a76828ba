cmake_minimum_required(VERSION 3.25)
project(bumpsim VERSION 0.1.0 LANGUAGES CXX)

# libsystemc-dev is built for C++17: the whole project stays on C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# libFuzzer harnesses (tests/fuzz, tests/fuzz/run_fuzzers.sh): clang only; every library is
# built with coverage, ASan and UBSan for them.
option(BUMPSIM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang)" OFF)
if(BUMPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BUMPSIM_FUZZ=ON needs clang (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config requires the command-line tools too.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Catch2 2 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(model)      # functional core: polar vectors, fixed point, rotation, illumination
add_subdirectory(tables)     # ROM tables and their generators
add_subdirectory(tlm)        # SystemC/TLM-2.0 modules around the core
add_subdirectory(traces)     # the trace tap and trace writers, fragment records, analysis scripts
add_subdirectory(testbench)  # CLI, configuration, scenes, reports: the bumpsim executable
include(cmake/install.cmake)  # cmake --install: headers, libraries, find_package(bumpsim)

# Every CTest timeout is given through bumpsim_test_timeout(VAR SECONDS), which multiplies it by
# BUMPSIM_TEST_TIMEOUT_SCALE: ./setup.sh sanitize sets 5, as ASan + UBSan run the tests several
# times slower (tests/fuzz/README.md, "Sanitizer build").
set(BUMPSIM_TEST_TIMEOUT_SCALE 1 CACHE STRING "Multiplier of every test's CTest timeout (a positive integer)")
if(NOT BUMPSIM_TEST_TIMEOUT_SCALE MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "BUMPSIM_TEST_TIMEOUT_SCALE must be a positive integer, not '${BUMPSIM_TEST_TIMEOUT_SCALE}'")
endif()
function(bumpsim_test_timeout out_var seconds)
  math(EXPR scaled "${seconds} * ${BUMPSIM_TEST_TIMEOUT_SCALE}")
  set(${out_var} ${scaled} PARENT_SCOPE)
endfunction()

if(BUMPSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
