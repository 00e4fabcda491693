#include "command.hpp"

#include <algorithm>
#include <iostream>

#include "common/file_io.hpp"

namespace gw::cli {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;
  return r;
}

Options::Options(const Args& args, const std::vector<std::string>& flags,
                 const std::vector<std::string>& valued) {
  auto in = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string key = a.substr(2), val;
      auto eq = key.find('=');
      if (eq != std::string::npos) {
        val = key.substr(eq + 1);
        key = key.substr(0, eq);
      }
      if (in(flags, key)) {
        values_[key] = "1";
      } else if (in(valued, key)) {
        if (eq == std::string::npos) {
          if (i + 1 >= args.size()) throw UsageError("option --" + key + " needs a value");
          val = args[++i];
        }
        values_[key] = val;
        pairs_.emplace_back(key, val);
      } else {
        throw UsageError("unknown option --" + key);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

std::string Options::get(const std::string& key, const std::string& def) const {
  auto it = values_.find(key);
  return it == values_.end() ? def : it->second;
}

double Options::getDouble(const std::string& key, double def) const {
  if (!has(key)) return def;
  try {
    std::size_t pos = 0;
    const double v = std::stod(get(key), &pos);
    if (pos != get(key).size()) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    throw UsageError("option --" + key + " expects a number, got '" + get(key) + "'");
  }
}

long Options::getInt(const std::string& key, long def) const {
  if (!has(key)) return def;
  try {
    std::size_t pos = 0;
    const long v = std::stol(get(key), &pos);
    if (pos != get(key).size()) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    throw UsageError("option --" + key + " expects an integer, got '" + get(key) + "'");
  }
}

void writeOutput(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
  } else {
    writeFileAtomic(path, text);
  }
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

}  // namespace gw::cli
