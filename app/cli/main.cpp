// grasp-cli: everything the workbench can do to a frame, from the shell.
// Exit status: 0 processed, 2 unusable input or bad option (one line on stderr).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "command.hpp"
#include "common/error.hpp"
#include "common/install_layout.hpp"
#ifdef GW_HAVE_DDS
#include "middleware/dds_frame_source.hpp"
#endif

namespace {

std::string commandName(const CLI::App& app) {
  const auto subs = app.get_subcommands();
  return subs.empty() ? std::string() : subs.front()->get_name();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gw::cli;
#ifdef GW_HAVE_DDS
  gw::dds::registerDdsSource();  // openSource("dds:/left/image_raw,/right/image_raw")
#endif
  CLI::App app{
      "grasp-cli: perception, grasp search, tracking, landmark learning and visual servoing "
      "(Recatala 2003) from the shell",
      "grasp-cli"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", std::string("grasp-cli ") + gw::versionString(),
                       "print the version and exit");
  std::map<std::string, Runner> runners;
  for (const auto& [name, c] : registry()) runners[name] = c.define(*app.add_subcommand(name, c.help));
  if (argc < 2) {
    std::cerr << app.help();
    return 2;
  }
  const std::string first = argv[1];
  if (first == "help") {
    std::cout << app.help();
    return 0;
  }
  if (!first.empty() && first[0] != '-' && !registry().count(first)) {
    std::cerr << "grasp-cli: unknown command '" << first << "' (try grasp-cli --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string cmd = commandName(app);
    std::cerr << "grasp-cli" << (cmd.empty() ? "" : " " + cmd) << ": " << e.what() << " (see grasp-cli "
              << (cmd.empty() ? "" : cmd + " ") << "--help)\n";
    return 2;
  }
  const std::string cmd = commandName(app);
  try {
    return runners.at(cmd)();
  } catch (const UsageError& e) {
    std::cerr << "grasp-cli " << cmd << ": " << e.what() << " (see grasp-cli " << cmd << " --help)\n";
    return 2;
  } catch (const gw::Error& e) {
    std::cerr << "grasp-cli " << cmd << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grasp-cli " << cmd << ": unexpected error: " << e.what() << "\n";
    return 2;
  }
}
