#include "camera/json_fields.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace gw {

namespace {
std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

JsonFields::JsonFields(const nlohmann::json& j, std::string path, std::string field)
    : j_(j), path_(std::move(path)), field_(std::move(field)) {
  if (!j_.is_object())
    throw InputError(path_, (field_.empty() ? std::string("document") : field_) + ": must be a JSON object");
}

std::string JsonFields::fieldName(const std::string& key) const {
  if (field_.empty()) return key;
  if (!key.empty() && key[0] == '[') return field_ + key;
  return field_ + "." + key;
}

void JsonFields::fail(const std::string& key, const std::string& problem) const {
  throw InputError(path_, fieldName(key) + ": " + problem);
}

const nlohmann::json& JsonFields::raw(const std::string& key) const {
  auto it = j_.find(key);
  if (it == j_.end()) fail(key, "missing required field");
  return *it;
}

double JsonFields::number(const std::string& key) const {
  const auto& v = raw(key);
  if (!v.is_number()) fail(key, "must be a number (got " + v.dump() + ")");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite");
  return d;
}

double JsonFields::number(const std::string& key, double def) const { return has(key) ? number(key) : def; }

double JsonFields::numberIn(const std::string& key, double min, double max) const {
  const double d = number(key);
  if (d < min || d > max) fail(key, "must be in [" + num(min) + ", " + num(max) + "] (got " + num(d) + ")");
  return d;
}

double JsonFields::numberIn(const std::string& key, double def, double min, double max) const {
  return has(key) ? numberIn(key, min, max) : def;
}

int JsonFields::integer(const std::string& key, int min, int max) const {
  const auto& v = raw(key);
  if (!v.is_number_integer()) fail(key, "must be an integer (got " + v.dump() + ")");
  const long long i = v.get<long long>();
  if (i < min || i > max)
    fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "] (got " +
                  std::to_string(i) + ")");
  return static_cast<int>(i);
}

int JsonFields::integer(const std::string& key, int def, int min, int max) const {
  return has(key) ? integer(key, min, max) : def;
}

bool JsonFields::flag(const std::string& key, bool def) const {
  if (!has(key)) return def;
  const auto& v = raw(key);
  if (!v.is_boolean()) fail(key, "must be true or false (got " + v.dump() + ")");
  return v.get<bool>();
}

std::string JsonFields::text(const std::string& key) const {
  const auto& v = raw(key);
  if (!v.is_string()) fail(key, "must be a string (got " + v.dump() + ")");
  return v.get<std::string>();
}

std::string JsonFields::text(const std::string& key, const std::string& def) const {
  return has(key) ? text(key) : def;
}

std::vector<double> JsonFields::numbers(const std::string& key, std::size_t n) const {
  const auto& v = raw(key);
  if (!v.is_array()) fail(key, "must be an array of numbers");
  if (n > 0 && v.size() != n)
    fail(key, "must have " + std::to_string(n) + " elements (got " + std::to_string(v.size()) + ")");
  if (v.empty()) fail(key, "must not be empty");
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      fail(key + "[" + std::to_string(i) + "]", "must be a finite number (got " + v[i].dump() + ")");
    out.push_back(v[i].get<double>());
  }
  return out;
}

JsonFields JsonFields::object(const std::string& key) const {
  const auto& v = raw(key);
  if (!v.is_object()) fail(key, "must be a JSON object");
  return JsonFields(v, path_, fieldName(key));
}

const nlohmann::json& JsonFields::array(const std::string& key) const {
  const auto& v = raw(key);
  if (!v.is_array()) fail(key, "must be an array");
  return v;
}

JsonFields JsonFields::element(const std::string& key, std::size_t i) const {
  const auto& a = array(key);
  const std::string name = key + "[" + std::to_string(i) + "]";
  if (i >= a.size()) fail(name, "index out of range");
  if (!a[i].is_object()) fail(name, "must be a JSON object");
  return JsonFields(a[i], path_, fieldName(name));
}

void JsonFields::rejectUnknown(std::initializer_list<const char*> known) const {
  for (auto it = j_.begin(); it != j_.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (ok) continue;
    std::string list;
    for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    fail(it.key(), "unknown field (expected one of: " + list + ")");
  }
}

}  // namespace gw
