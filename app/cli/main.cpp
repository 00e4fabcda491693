// grasp-cli: everything the workbench can do to a frame, from the shell.
#include <exception>
#include <iostream>

#include "command.hpp"
#include "common/error.hpp"

int main(int argc, char** argv) {
  using namespace gw::cli;
  auto usage = [] {
    std::cerr << "usage: grasp-cli COMMAND [options]\n\ncommands:\n";
    for (const auto& [name, c] : registry())
      std::cerr << "  " << name << " " << c.usage << "\n      " << c.help << "\n";
  };
  if (argc < 2) {
    usage();
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage();
    return 0;
  }
  auto it = registry().find(cmd);
  if (it == registry().end()) {
    std::cerr << "grasp-cli: unknown command '" << cmd << "' (try grasp-cli --help)\n";
    return 2;
  }
  Args args(argv + 2, argv + argc);
  try {
    return it->second.run(args);
  } catch (const UsageError& e) {
    std::cerr << "grasp-cli " << cmd << ": " << e.what() << "\nusage: grasp-cli " << cmd << " "
              << it->second.usage << "\n";
    return 2;
  } catch (const gw::Error& e) {
    std::cerr << "grasp-cli " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grasp-cli " << cmd << ": unexpected error: " << e.what() << "\n";
    return 2;
  }
}
