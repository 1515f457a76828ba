// libsystemc.so refers to sc_main; the bumpsim executables have their own main() and build
// and run the simulation from ordinary code, so this one is never called.
#include <systemc>

#include <iostream>

int sc_main(int, char**) {
    std::cerr << "bumpsim: sc_main is not an entry point of this program\n";
    return 70;
}
