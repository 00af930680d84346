// Runs the real lumo binary for the end-to-end tests: exit code, stdout and stderr. Output is
// captured in files beside the scratch folder, so the folder holds only what lumo wrote.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "TestSupport.h"

namespace lumo::test {

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `args` is passed through the shell: quote paths with quoted().
inline CliRun lumo(const ScratchDir& dir, const std::string& args) {
    const std::filesystem::path base = dir.path().parent_path() / dir.path().filename();
    const std::filesystem::path outPath = base.string() + ".stdout";
    const std::filesystem::path errPath = base.string() + ".stderr";
    const std::string command = std::string(LUMO_BINARY) + " " + args + " > '" + outPath.string() +
                                "' 2> '" + errPath.string() + "'";
    const int status = std::system(command.c_str());
    CliRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(outPath);
    run.err = slurp(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return run;
}

inline std::string quoted(const std::filesystem::path& p) {
    return "'" + p.string() + "'";
}

}  // namespace lumo::test
