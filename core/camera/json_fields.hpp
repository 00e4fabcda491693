#pragma once
// Typed access to the fields of a JSON object read from a file, with errors
// that name the file and the field path:
//   InputError("samples/scenes/x.json", "objects[1].depth_m: must be > 0 (got -1)").
// Used by the calibration and scene loaders.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gw {

class JsonFields {
 public:
  /// `j` must be an object (InputError otherwise). `field` is the path of `j`
  /// inside the file ("" for the root).
  JsonFields(const nlohmann::json& j, std::string path, std::string field = "");

  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& raw(const std::string& key) const;  ///< required, any type
  const nlohmann::json& json() const { return j_; }

  double number(const std::string& key) const;  ///< required finite number
  double number(const std::string& key, double def) const;
  /// Required/optional number in [min, max].
  double numberIn(const std::string& key, double min, double max) const;
  double numberIn(const std::string& key, double def, double min, double max) const;
  int integer(const std::string& key, int def, int min, int max) const;
  int integer(const std::string& key, int min, int max) const;  ///< required
  bool flag(const std::string& key, bool def) const;
  std::string text(const std::string& key) const;  ///< required string
  std::string text(const std::string& key, const std::string& def) const;
  /// A number array of exactly `n` elements (n = 0: any length >= 1).
  std::vector<double> numbers(const std::string& key, std::size_t n = 0) const;
  JsonFields object(const std::string& key) const;  ///< required object
  /// Required array; each element checked by the caller via element().
  const nlohmann::json& array(const std::string& key) const;
  JsonFields element(const std::string& key, std::size_t i) const;  ///< array(key)[i] as object

  /// Refuses keys not in `known` (catches typos): "cameras.lefft: unknown field (expected one of ...)".
  void rejectUnknown(std::initializer_list<const char*> known) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  std::string fieldName(const std::string& key) const;  ///< "cameras.left.f_m"
  const std::string& path() const { return path_; }
  const std::string& field() const { return field_; }

 private:
  const nlohmann::json& j_;
  std::string path_, field_;
};

}  // namespace gw
