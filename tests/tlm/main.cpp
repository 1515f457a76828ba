// The SystemC tests' main: sc_main runs the Catch2 session. Every TEST_CASE runs in its own
// process (catch_discover_tests), because SystemC elaborates once per process. SystemC
// warnings are made errors: they throw, sc_start rethrows, the test fails.
#define CATCH_CONFIG_RUNNER
#include <systemc>
#undef CHECK
#include <catch2/catch.hpp>

#include <cstdlib>

int sc_main(int argc, char** argv) {
    sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DISPLAY | sc_core::SC_THROW);
    return Catch::Session().run(argc, argv);
}

namespace {
// Before the first SystemC object: no copyright banner in the test output.
const int banner_off = setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
}  // namespace
