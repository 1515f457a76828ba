#include "tests/support/child_process.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bumpsim::test {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

command_result run_command_line(const std::string& command_line, const std::string& scratch) {
    const std::string out = scratch + "/child.stdout", err = scratch + "/child.stderr";
    const int raw = std::system((command_line + " >'" + out + "' 2>'" + err + "'").c_str());
    command_result r;
    r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

}  // namespace bumpsim::test
