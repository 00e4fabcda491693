#pragma once
// Option helpers shared by the grasp-cli commands (CLI11).
//
// ParameterOptions generates the parameter options of a command from the parameter
// specs (common/parameters.hpp), so a new parameter is on the command line without
// touching the CLI: --NAME VALUE for every spec (help: description, range, default),
// --param NAME=VALUE (repeatable), --params FILE.json and --help-params. apply() sets
// them with ParameterSet::setFromText, so a bad value gets the parameter's own message
// ("parameter alpha_deg = 500 is out of range ...").
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "common/parameters.hpp"

namespace gw::cli {

/// The parameters of perception (thesis 4.2) and grasp search (5.2), as the image commands
/// (search, eval, qualitymap, composite, and track with its own) take them.
ParameterSet perceptionGraspParameters();
/// perceptionGraspParameters() and the mechanics preset's: the simulator's (execution) and
/// the re-ranking's (mechanics_candidates, mechanics_samples), for search and eval.
ParameterSet rankingParameters();

/// Check for a numeric option: "expects a number, got 'abc'" (CLI11 prefixes the option).
CLI::Validator numberText();
/// Check for an integer option: "expects an integer, got '1.5'".
CLI::Validator integerText();

/// Sets a parameter from command-line text (ParameterSet::setFromText). An unknown name
/// is a UsageError (with `hint`, e.g. where to list the names); a bad value a ParameterError.
void setParameterText(ParameterSet& set, const std::string& name, const std::string& text,
                      const std::string& hint = "");
/// "NAME=VALUE" of --param: splits the pair (UsageError when malformed) and sets it.
void setParamOption(ParameterSet& set, const std::string& pair, const std::string& hint = "");

/// "a,b,c" -> numbers; UsageError naming the option for anything else.
std::vector<double> numberList(const std::string& option, const std::string& text);

/// The positional arguments must be exactly `n`; else a UsageError: `missing` when there
/// are none, "expected <what>" otherwise.
void requirePositionals(const std::vector<std::string>& v, std::size_t n, const std::string& missing,
                        const std::string& what);

class ParameterOptions {
 public:
  /// Adds the options for `specs` to `app` (which must outlive this object).
  ParameterOptions(CLI::App& app, const std::vector<ParamSpec>& specs);
  /// A short alias --OPTION VALUE of parameter `name`; `then` runs after it was set
  /// (e.g. --threshold also selects the manual method).
  void alias(const std::string& option, const std::string& name,
             std::function<void(ParameterSet&)> then = {});
  /// Sets `set` from the command line: the --params file first, then every --NAME,
  /// alias and --param in command-line order (the last one wins).
  void apply(ParameterSet& set) const;
  /// --help-params was given: print() the list and exit 0.
  bool listRequested() const { return list_; }
  void print(std::ostream& out) const;

 private:
  struct Target {
    std::string name;  ///< parameter; empty for --param NAME=VALUE
    std::function<void(ParameterSet&)> then;
  };
  CLI::App* app_;
  std::vector<ParamSpec> specs_;
  std::map<const CLI::Option*, Target> targets_;
  std::map<std::string, std::string> aliases_;
  std::string params_file_, hint_;
  bool list_ = false;
};

}  // namespace gw::cli
