#pragma once
// The parameter interface of the architecture (thesis ch. 3: "for each
// parameter not specified during the setting up of the component, a default
// value will be assumed").
//
// Every parameter has a name, a type, a default, a range (numbers) or a list of
// choices (enums), a unit and a one-line description. A ParameterSet can be
// enumerated (the GUI builds its panel from it), validated (an out-of-range
// value is refused with a ParameterError naming the parameter and its range),
// and saved to / loaded from JSON.
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <variant>
#include <vector>

namespace gw {

enum class ParamType { Bool, Int, Double, Choice, String };

/// A parameter value. Int parameters hold int64_t, Choice and String hold std::string.
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParamSpec {
  std::string name;  ///< unique key, snake_case with a unit suffix (e.g. "alpha_deg")
  ParamType type = ParamType::Double;
  ParamValue default_value;
  double min = 0.0;  ///< inclusive range for Int and Double
  double max = 0.0;
  std::vector<std::string> choices;  ///< allowed values for Choice
  std::string unit;                  ///< "deg", "px", "m", "" ...
  std::string description;           ///< one line, shown as tooltip
  std::string group;                 ///< component / panel section, e.g. "perception"

  static ParamSpec boolean(std::string name, bool def, std::string description, std::string group = {});
  static ParamSpec integer(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                           std::string unit, std::string description, std::string group = {});
  static ParamSpec real(std::string name, double def, double min, double max, std::string unit,
                        std::string description, std::string group = {});
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string description, std::string group = {});
  static ParamSpec text(std::string name, std::string def, std::string description, std::string group = {});

  /// Throws ParameterError if `v` has the wrong type or lies out of range.
  /// An Int given for a Double parameter is accepted (and converted by coerce()).
  void validate(const ParamValue& v) const;
  /// Returns `v` converted to this spec's type (Int -> Double), after validate().
  ParamValue coerce(const ParamValue& v) const;
  /// "[160, 180] deg" or "{valley, otsu, manual}" for messages and tooltips.
  std::string rangeText() const;
};

std::string toString(const ParamValue& v);

/// The field table of a parameter struct S (common/param_table.hpp).
template <class S>
class ParamTable;

/// An ordered set of parameter specs with their current values.
class ParameterSet {
 public:
  ParameterSet() = default;
  explicit ParameterSet(std::vector<ParamSpec> specs);

  /// Adds specs (e.g. of another component); a duplicate name is a ParameterError.
  void add(const std::vector<ParamSpec>& specs);
  void merge(const ParameterSet& other);  ///< adds other's specs with their current values

  const std::vector<ParamSpec>& specs() const { return specs_; }
  bool has(const std::string& name) const;
  const ParamSpec& spec(const std::string& name) const;  ///< throws ParameterError if unknown

  /// Validates and sets; throws ParameterError ("alpha_deg = 200 is out of range [90, 180] deg").
  void set(const std::string& name, const ParamValue& value);
  /// Parses `text` as the parameter's type (bool: true/false/1/0/yes/no/on/off; int; number;
  /// choice/string as is), validates and sets it. Used by every command-line tool
  /// (--param name=value). Throws ParameterError naming the parameter, what it expects and
  /// the text ("parameter alpha_deg expects a number, got 'abc'"); nothing changes on error.
  void setFromText(const std::string& name, const std::string& text);
  const ParamValue& value(const std::string& name) const;
  void reset(const std::string& name);  ///< back to the default
  void resetAll();
  bool isDefault(const std::string& name) const;

  bool getBool(const std::string& name) const;
  std::int64_t getInt(const std::string& name) const;
  double getDouble(const std::string& name) const;              ///< also reads Int parameters
  const std::string& getString(const std::string& name) const;  ///< Choice or String

  /// {"alpha_deg": 160, ...}; every parameter is written.
  nlohmann::json toJson() const;
  /// Reads values; an unknown key or a bad value throws ParameterError naming it.
  /// Keys absent from `j` keep their current value. All-or-nothing: on error no value changes.
  void fromJson(const nlohmann::json& j);

  /// Changes whenever a spec is added or a value changes (set() of the current value does not
  /// change it); never repeats, not even across sets (a copy keeps its source's revision).
  /// Components rebuild their typed parameter structs only when it changed.
  std::uint64_t revision() const { return revision_; }

  void saveFile(const std::string& path) const;  ///< atomic (temporary file + rename)
  void loadFile(const std::string& path);        ///< InputError / ParameterError naming the file

 private:
  std::vector<ParamSpec> specs_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, std::size_t> index_;
  std::uint64_t revision_ = 0;
  void touch();
};

}  // namespace gw
