#include "command.hpp"

#include <iostream>

#include "common/file_io.hpp"

namespace gw::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

Registration::Registration(std::string name, std::string help, DefineFn define) {
  registry()[name] = Command{name, std::move(help), define};
}

void writeOutput(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
  } else {
    writeFileAtomic(path, text);
  }
}

}  // namespace gw::cli
