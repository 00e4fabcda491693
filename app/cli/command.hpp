#pragma once
// Sub-command registry of grasp-cli. Each command is one file that declares its
// options on its own CLI11 sub-app (help text per option) and registers itself:
//
//   Runner defineServo(CLI::App& app) {
//     auto o = std::make_shared<ServoOptions>();
//     app.add_option("--frames", o->frames, "frames to run")->check(integerText());
//     return [o] { return runServo(*o); };
//   }
//   const Registration servoCommand{"servo", "one-line help", &defineServo};  // a name unique in app/cli
//
// The runner is called after parsing and returns the process exit status: 0 input
// processed (whatever the outcome), 2 unusable input or bad option (it throws
// UsageError or gw::Error; main() prints one line on stderr and exits with 2).
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

namespace CLI {
class App;
}

namespace gw::cli {

using Runner = std::function<int()>;
using DefineFn = Runner (*)(CLI::App& app);

struct Command {
  std::string name, help;
  DefineFn define;
};

/// Every registered command by name (filled by the Registration objects at start-up).
std::map<std::string, Command>& registry();

struct Registration {
  Registration(std::string name, std::string help, DefineFn define);
};

/// Thrown for a bad command line; main() prints it and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `text` to `path` atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& text);

}  // namespace gw::cli
