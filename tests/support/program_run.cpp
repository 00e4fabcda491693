#include "support/program_run.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace gw::test {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

ProgramRun runProgram(const std::string& program, const std::string& args) {
  const std::string dir = tempDir();
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  std::string cmd = shellQuote(program);
  cmd.append(" ").append(args).append(" >").append(shellQuote(out)).append(" 2>").append(shellQuote(err));
  const int st = std::system(cmd.c_str());
  return ProgramRun{WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(out), slurp(err)};
}

ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args) {
  std::string joined;
  for (const auto& a : args) joined.append(joined.empty() ? "" : " ").append(shellQuote(a));
  return runProgram(program, joined);
}

}  // namespace gw::test
