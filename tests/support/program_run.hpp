#pragma once
// Running the project's programs (grasp-cli, grasp-robot) from a test, as a user's
// shell would, with their exit status and both output streams captured.
#include <string>
#include <vector>

namespace gw::test {

/// What a program run left: its exit status (-1 if it did not exit normally), stdout, stderr.
struct ProgramRun {
  int code = -1;
  std::string out, err;
};

/// The whole content of a file ("" when it cannot be read).
std::string slurp(const std::string& path);
/// `s` quoted for a POSIX shell.
std::string shellQuote(const std::string& s);
/// Runs `program` with `args` appended verbatim (shell syntax allowed), in a fresh temporary
/// folder's capture files.
ProgramRun runProgram(const std::string& program, const std::string& args);
/// Runs `program` with each of `args` quoted as one argument.
ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args);

}  // namespace gw::test
