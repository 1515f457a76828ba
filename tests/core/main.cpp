// The Catch2 main of the numeric core tests (nothing else belongs in this file: it is the
// slowest one to compile).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
