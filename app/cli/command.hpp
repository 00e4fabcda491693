#pragma once
#include "common/parameters.hpp"
// Sub-command registry of grasp-cli. A command file defines
//   static const gw::cli::Registration reg{"search", "IMAGE [options]", "one-line help", &runSearch};
// runX returns the process exit status: 0 processed (whatever the outcome),
// 2 unusable input or bad option (after printing one line on stderr).
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace gw::cli {

using Args = std::vector<std::string>;
using CommandFn = int (*)(const Args& args);

struct Command {
  std::string name, usage, help;
  CommandFn run;
};

std::map<std::string, Command>& registry();

struct Registration {
  Registration(std::string name, std::string usage, std::string help, CommandFn run) {
    registry()[name] = Command{name, std::move(usage), std::move(help), run};
  }
};

/// Small option parser: "--key value" / "--flag" / positionals. Unknown options
/// are an error naming the option.
class Options {
 public:
  /// `flags` are options without a value, `valued` options take one.
  Options(const Args& args, const std::vector<std::string>& flags, const std::vector<std::string>& valued);
  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string get(const std::string& key, const std::string& def = "") const;
  double getDouble(const std::string& key, double def) const;  ///< throws UsageError if not a number
  long getInt(const std::string& key, long def) const;
  /// Every "--key value" pair in order of appearance (for parameter overrides).
  const std::vector<std::pair<std::string, std::string>>& pairs() const { return pairs_; }

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::vector<std::pair<std::string, std::string>> pairs_;
};

/// Thrown for a bad command line; main() prints it and exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Sets a parameter from command-line text (ParameterSet::setFromText). An unknown name
/// is a UsageError (with `hint`, e.g. where to list the names); a bad value a ParameterError.
void setParameterText(ParameterSet& set, const std::string& name, const std::string& text,
                      const std::string& hint = "");
/// "--param NAME=VALUE": splits the pair (UsageError when malformed) and sets it.
void setParamOption(ParameterSet& set, const std::string& pair, const std::string& hint = "");

/// Writes `text` to `path` atomically, or to stdout when path is "-".
void writeOutput(const std::string& path, const std::string& text);

}  // namespace gw::cli
