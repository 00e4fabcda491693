#include "options.hpp"

#include <sstream>
#include <string>

#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw::cli {

ParameterSet perceptionGraspParameters() {
  ParameterSet set(PerceptionParams::specs());
  set.add(GraspParams::specs());
  return set;
}
ParameterSet rankingParameters() {
  ParameterSet set = perceptionGraspParameters();
  set.add(ExecutionParams::specs());
  set.add(RobustRankingParams::specs());
  return set;
}
namespace {

bool parsesAs(const std::string& s, bool integer) {
  try {
    std::size_t pos = 0;
    if (integer) {
      (void)std::stol(s, &pos);
    } else {
      (void)std::stod(s, &pos);
    }
    return pos == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::string typeName(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::Bool:
      return "BOOL";
    case ParamType::Int:
      return "INT";
    case ParamType::Double:
      return "NUMBER";
    case ParamType::Choice:
      return "CHOICE";
    case ParamType::String:
      return "TEXT";
  }
  return "VALUE";
}

std::string helpText(const ParamSpec& s) {
  return s.description + " " + s.rangeText() + ", default " + toString(s.default_value);
}

}  // namespace

CLI::Validator numberText() {
  return CLI::Validator(
      [](std::string& s) { return parsesAs(s, false) ? std::string() : "expects a number, got '" + s + "'"; },
      "", "number");
}

CLI::Validator integerText() {
  return CLI::Validator(
      [](std::string& s) {
        return parsesAs(s, true) ? std::string() : "expects an integer, got '" + s + "'";
      },
      "", "integer");
}

void setParameterText(ParameterSet& set, const std::string& name, const std::string& text,
                      const std::string& hint) {
  if (!set.has(name)) throw UsageError("unknown parameter '" + name + "'" + hint);
  set.setFromText(name, text);
}

void setParamOption(ParameterSet& set, const std::string& pair, const std::string& hint) {
  const auto eq = pair.find('=');
  if (eq == std::string::npos || eq == 0) throw UsageError("--param expects name=value, got '" + pair + "'");
  setParameterText(set, pair.substr(0, eq), pair.substr(eq + 1), hint);
}

void requirePositionals(const std::vector<std::string>& v, std::size_t n, const std::string& missing,
                        const std::string& what) {
  if (v.empty() && n > 0) throw UsageError(missing);
  if (v.size() != n) throw UsageError("expected " + what + ", got " + std::to_string(v.size()));
}

ParameterOptions::ParameterOptions(CLI::App& app, const std::vector<ParamSpec>& specs)
    : app_(&app), specs_(specs), hint_(" (see grasp-cli " + app.get_name() + " --help-params)") {
  app.add_option("--params", params_file_, "parameter-set JSON file, applied before the other options")
      ->type_name("FILE.json");
  CLI::Option* pair =
      app.add_option("--param", "set parameter NAME to VALUE (repeatable; list: --help-params)")
          ->type_name("NAME=VALUE")
          ->take_all()
          ->expected(1)
          ->allow_extra_args(false);
  targets_[pair] = Target{};
  app.add_flag("--help-params", list_, "list the parameters with their range and default, and exit");
  for (const ParamSpec& s : specs_) {
    if (app.get_option_no_throw("--" + s.name)) continue;  // a command option of that name wins
    const std::string help = helpText(s);
    CLI::Option* o = app.add_option("--" + s.name, help)
                         ->type_name(typeName(s))
                         ->group("Parameters (" + (s.group.empty() ? std::string("other") : s.group) + ")")
                         ->take_all()
                         ->expected(1)
                         ->allow_extra_args(false);
    targets_[o] = Target{s.name, {}};
  }
}

void ParameterOptions::alias(const std::string& option, const std::string& name,
                             std::function<void(ParameterSet&)> then) {
  const std::string help = "same as --" + name;
  CLI::Option* o = app_->add_option("--" + option, help)
                       ->type_name("VALUE")
                       ->take_all()
                       ->expected(1)
                       ->allow_extra_args(false);
  targets_[o] = Target{name, std::move(then)};
  aliases_[option] = name;
}

void ParameterOptions::apply(ParameterSet& set) const {
  if (!params_file_.empty()) set.loadFile(params_file_);
  std::map<const CLI::Option*, std::size_t> next;
  for (const CLI::Option* o : app_->parse_order()) {
    const auto it = targets_.find(o);
    if (it == targets_.end()) continue;
    const std::string& text = o->results().at(next[o]++);
    if (it->second.name.empty()) {
      setParamOption(set, text, hint_);
    } else {
      setParameterText(set, it->second.name, text, hint_);
      if (it->second.then) it->second.then(set);
    }
  }
}

void ParameterOptions::print(std::ostream& out) const {
  for (const ParamSpec& s : specs_)
    out << "  --param " << s.name << "=<" << toString(s.default_value) << ">  " << s.rangeText() << "  ["
        << s.group << "] " << s.description << "\n";
  for (const auto& [a, n] : aliases_) out << "  --" << a << " = --param " << n << "\n";
}

/// "a,b,c" -> numbers; UsageError naming the option for anything else.
std::vector<double> numberList(const std::string& option, const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t pos = 0;
    double x = 0;
    try {
      x = std::stod(item, &pos);
    } catch (const std::exception&) {
      pos = std::string::npos;
    }
    if (item.empty() || pos != item.size())
      throw UsageError(option + " expects comma-separated numbers, got '" + text + "'");
    v.push_back(x);
  }
  if (v.empty() || text.back() == ',')
    throw UsageError(option + " expects comma-separated numbers, got '" + text + "'");
  return v;
}

}  // namespace gw::cli
