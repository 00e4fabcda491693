#include "common/parameters.hpp"

#include <atomic>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/file_io.hpp"

namespace gw {

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string description, std::string group) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Bool;
  s.default_value = def;
  s.description = std::move(description);
  s.group = std::move(group);
  return s;
}

ParamSpec ParamSpec::integer(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                             std::string unit, std::string description, std::string group) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Int;
  s.default_value = def;
  s.min = static_cast<double>(min);
  s.max = static_cast<double>(max);
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.group = std::move(group);
  return s;
}

ParamSpec ParamSpec::real(std::string name, double def, double min, double max, std::string unit,
                          std::string description, std::string group) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Double;
  s.default_value = def;
  s.min = min;
  s.max = max;
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.group = std::move(group);
  return s;
}

ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string description, std::string group) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::Choice;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  s.group = std::move(group);
  return s;
}

ParamSpec ParamSpec::text(std::string name, std::string def, std::string description, std::string group) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::String;
  s.default_value = std::move(def);
  s.description = std::move(description);
  s.group = std::move(group);
  return s;
}

namespace {
std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}
}  // namespace

std::string toString(const ParamValue& v) {
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (auto d = std::get_if<double>(&v)) return fmt(*d);
  return std::get<std::string>(v);
}

std::string ParamSpec::rangeText() const {
  switch (type) {
    case ParamType::Bool:
      return "{true, false}";
    case ParamType::String:
      return "text";
    case ParamType::Choice: {
      std::string s = "{";
      for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
      return s + "}";
    }
    case ParamType::Int:
    case ParamType::Double: {
      std::string s = "[" + fmt(min) + ", " + fmt(max) + "]";
      if (!unit.empty()) s += " " + unit;
      return s;
    }
  }
  return {};
}

void ParamSpec::validate(const ParamValue& v) const {
  auto bad = [&](const std::string& why) {
    throw ParameterError("parameter '" + name + "' = " + toString(v) + " " + why);
  };
  switch (type) {
    case ParamType::Bool:
      if (!std::holds_alternative<bool>(v)) bad("is not a boolean");
      return;
    case ParamType::String:
      if (!std::holds_alternative<std::string>(v)) bad("is not a text");
      return;
    case ParamType::Choice: {
      if (!std::holds_alternative<std::string>(v)) bad("is not one of " + rangeText());
      const auto& s = std::get<std::string>(v);
      for (const auto& c : choices)
        if (c == s) return;
      bad("is not one of " + rangeText());
      return;
    }
    case ParamType::Int: {
      if (!std::holds_alternative<std::int64_t>(v)) bad("is not an integer");
      const double x = static_cast<double>(std::get<std::int64_t>(v));
      if (x < min || x > max) bad("is out of range " + rangeText());
      return;
    }
    case ParamType::Double: {
      double x = 0;
      if (auto d = std::get_if<double>(&v))
        x = *d;
      else if (auto i = std::get_if<std::int64_t>(&v))
        x = static_cast<double>(*i);
      else
        bad("is not a number");
      if (!std::isfinite(x)) bad("is not finite");
      if (x < min || x > max) bad("is out of range " + rangeText());
      return;
    }
  }
}

ParamValue ParamSpec::coerce(const ParamValue& v) const {
  validate(v);
  if (type == ParamType::Double)
    if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return v;
}

ParameterSet::ParameterSet(std::vector<ParamSpec> specs) { add(specs); }

void ParameterSet::touch() {
  static std::atomic<std::uint64_t> counter{0};
  revision_ = ++counter;
}

void ParameterSet::add(const std::vector<ParamSpec>& specs) {
  for (const auto& s : specs) {
    if (index_.count(s.name)) throw ParameterError("parameter '" + s.name + "' is declared twice");
    s.validate(s.default_value);
    index_[s.name] = specs_.size();
    specs_.push_back(s);
    values_[s.name] = s.coerce(s.default_value);
  }
  touch();
}

void ParameterSet::merge(const ParameterSet& other) {
  add(other.specs());
  for (const auto& s : other.specs()) values_[s.name] = other.value(s.name);
  touch();
}

bool ParameterSet::has(const std::string& name) const { return index_.count(name) > 0; }

const ParamSpec& ParameterSet::spec(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw ParameterError("unknown parameter '" + name + "'");
  return specs_[it->second];
}

void ParameterSet::set(const std::string& name, const ParamValue& value) {
  ParamValue v = spec(name).coerce(value);
  ParamValue& slot = values_[name];
  if (slot == v) return;
  slot = std::move(v);
  touch();
}

void ParameterSet::setFromText(const std::string& name, const std::string& text) {
  const ParamSpec& s = spec(name);
  auto bad = [&](const char* what) {
    return ParameterError("parameter " + name + " expects " + what + ", got '" + text + "'");
  };
  switch (s.type) {
    case ParamType::Bool:
      if (text == "1" || text == "true" || text == "yes" || text == "on") return set(name, true);
      if (text == "0" || text == "false" || text == "no" || text == "off") return set(name, false);
      throw bad("true or false");
    case ParamType::Int: {
      std::size_t pos = 0;
      long long v = 0;
      try {
        v = std::stoll(text, &pos);
      } catch (const std::exception&) {
        throw bad("an integer");
      }
      if (pos != text.size()) throw bad("an integer");
      return set(name, static_cast<std::int64_t>(v));
    }
    case ParamType::Double: {
      std::size_t pos = 0;
      double v = 0;
      try {
        v = std::stod(text, &pos);
      } catch (const std::exception&) {
        throw bad("a number");
      }
      if (pos != text.size()) throw bad("a number");
      if (!std::isfinite(v)) throw bad("a finite number");
      return set(name, v);
    }
    default:
      return set(name, text);
  }
}

const ParamValue& ParameterSet::value(const std::string& name) const {
  spec(name);
  return values_.at(name);
}

void ParameterSet::reset(const std::string& name) { set(name, spec(name).default_value); }

void ParameterSet::resetAll() {
  for (const auto& s : specs_) values_[s.name] = s.coerce(s.default_value);
  touch();
}

bool ParameterSet::isDefault(const std::string& name) const {
  return value(name) == spec(name).coerce(spec(name).default_value);
}

bool ParameterSet::getBool(const std::string& name) const {
  const auto& v = value(name);
  if (auto b = std::get_if<bool>(&v)) return *b;
  throw ParameterError("parameter '" + name + "' is not a boolean");
}

std::int64_t ParameterSet::getInt(const std::string& name) const {
  const auto& v = value(name);
  if (auto i = std::get_if<std::int64_t>(&v)) return *i;
  throw ParameterError("parameter '" + name + "' is not an integer");
}

double ParameterSet::getDouble(const std::string& name) const {
  const auto& v = value(name);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw ParameterError("parameter '" + name + "' is not a number");
}

const std::string& ParameterSet::getString(const std::string& name) const {
  const auto& v = value(name);
  if (auto s = std::get_if<std::string>(&v)) return *s;
  throw ParameterError("parameter '" + name + "' is not a text");
}

nlohmann::json ParameterSet::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : specs_) {
    const auto& v = values_.at(s.name);
    std::visit([&](const auto& x) { j[s.name] = x; }, v);
  }
  return j;
}

void ParameterSet::fromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw ParameterError("parameters must be a JSON object");
  std::map<std::string, ParamValue> staged;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const ParamSpec& s = spec(it.key());
    ParamValue v;
    const auto& x = it.value();
    if (x.is_boolean())
      v = x.get<bool>();
    else if (x.is_number_integer())
      v = x.get<std::int64_t>();
    else if (x.is_number())
      v = x.get<double>();
    else if (x.is_string())
      v = x.get<std::string>();
    else
      throw ParameterError("parameter '" + it.key() + "' has a value of unsupported JSON type");
    staged[s.name] = s.coerce(v);
  }
  for (auto& [k, v] : staged) values_[k] = std::move(v);
  touch();
}

void ParameterSet::saveFile(const std::string& path) const { writeFileAtomic(path, toJson().dump(2) + "\n"); }

void ParameterSet::loadFile(const std::string& path) {
  const nlohmann::json j = readJsonFile(path);
  try {
    fromJson(j.contains("parameters") && j.size() <= 2 && j["parameters"].is_object() ? j["parameters"] : j);
  } catch (const ParameterError& e) {
    throw InputError(path, e.what());
  }
}

}  // namespace gw
