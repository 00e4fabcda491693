#pragma once
// One field table per parameter struct: each row names a parameter, the struct
// member it maps to (member pointer or accessor), its range, unit and
// description; its default is the member's value in a default-constructed
// struct. The table generates the struct's ParamSpecs (specs()), reads the
// struct from a ParameterSet (fromParameters(): names absent from the set keep
// the default) and writes it back (toParameters()). Example:
//
//   using F = ParamFields<GraspParams>;
//   static const ParamTable<GraspParams> t("grasp", {
//       F::real("alpha_deg", &GraspParams::alpha_deg, 0, 179.9, "deg", "curvature threshold"),
//       F::choice("curvature_function", &GraspParams::curvature_function, kCurvatureFunctionTable, "...")});
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"

namespace gw {

template <class S>
struct ParamField {
  ParamSpec spec;                                  ///< without its default (taken from S{})
  std::function<ParamValue(const S&)> get;         ///< the member as a parameter value
  std::function<void(S&, const ParamValue&)> put;  ///< a validated parameter value into the member
};

/// Row builders. `acc` is a member pointer (&S::x) or an accessor returning a
/// reference to the member for both S& and const S& ([](auto& s) -> auto& { return s.a.x; }).
template <class S>
struct ParamFields {
  /// A real parameter; the parameter value is member * scale (e.g. 180/pi for a rad member shown in deg).
  template <class Acc>
  static ParamField<S> real(std::string name, Acc acc, double min, double max, std::string unit,
                            std::string description, double scale = 1.0) {
    return {
        ParamSpec::real(std::move(name), 0.0, min, max, std::move(unit), std::move(description)),
        [acc, scale](const S& s) -> ParamValue { return static_cast<double>(std::invoke(acc, s)) * scale; },
        [acc, scale](S& s, const ParamValue& v) {
          using T = std::remove_reference_t<decltype(std::invoke(acc, s))>;
          std::invoke(acc, s) = static_cast<T>(std::get<double>(v) / scale);
        }};
  }
  template <class Acc>
  static ParamField<S> integer(std::string name, Acc acc, std::int64_t min, std::int64_t max,
                               std::string unit, std::string description) {
    return {ParamSpec::integer(std::move(name), 0, min, max, std::move(unit), std::move(description)),
            [acc](const S& s) -> ParamValue { return static_cast<std::int64_t>(std::invoke(acc, s)); },
            [acc](S& s, const ParamValue& v) {
              using T = std::remove_reference_t<decltype(std::invoke(acc, s))>;
              std::invoke(acc, s) = static_cast<T>(std::get<std::int64_t>(v));
            }};
  }
  template <class Acc>
  static ParamField<S> boolean(std::string name, Acc acc, std::string description) {
    return {ParamSpec::boolean(std::move(name), false, std::move(description)),
            [acc](const S& s) -> ParamValue { return static_cast<bool>(std::invoke(acc, s)); },
            [acc](S& s, const ParamValue& v) { std::invoke(acc, s) = std::get<bool>(v); }};
  }
  /// A choice parameter whose values are the names of `table` (an EnumTable).
  template <class Acc, class E, std::size_t N>
  static ParamField<S> choice(std::string name, Acc acc, const EnumTable<E, N>& table,
                              std::string description) {
    return {ParamSpec::choice(std::move(name), table.entries[0].name, table.names(), std::move(description)),
            [acc, &table](const S& s) -> ParamValue { return std::string(table.name(std::invoke(acc, s))); },
            [acc, &table](S& s, const ParamValue& v) {
              std::invoke(acc, s) = table.parse(std::get<std::string>(v));
            }};
  }
};

template <class S>
class ParamTable {
 public:
  /// `check` runs on the struct read by fromParameters() (cross-field rules); it throws ParameterError.
  ParamTable(std::string group, std::vector<ParamField<S>> fields, std::function<void(const S&)> check = {})
      : fields_(std::move(fields)), check_(std::move(check)) {
    const S d{};
    for (auto& f : fields_) {
      f.spec.group = group;
      f.spec.default_value = f.get(d);
    }
  }

  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> s;
    for (const auto& f : fields_) s.push_back(f.spec);
    return s;
  }
  /// The struct with the values of `p`; parameters absent from `p` keep their default.
  S fromParameters(const ParameterSet& p) const {
    S s{};
    for (const auto& f : fields_) {
      if (!p.has(f.spec.name)) continue;
      f.put(s, read(p, f.spec));
    }
    if (check_) check_(s);
    return s;
  }
  /// Writes every field into `p` (which must hold specs(); out-of-range values throw ParameterError).
  void toParameters(const S& s, ParameterSet& p) const {
    for (const auto& f : fields_) p.set(f.spec.name, f.get(s));
  }
  const std::vector<ParamField<S>>& fields() const { return fields_; }

 private:
  static ParamValue read(const ParameterSet& p, const ParamSpec& spec) {
    switch (spec.type) {
      case ParamType::Bool:
        return p.getBool(spec.name);
      case ParamType::Int:
        return p.getInt(spec.name);
      case ParamType::Double:
        return p.getDouble(spec.name);
      default:
        return p.getString(spec.name);
    }
  }
  std::vector<ParamField<S>> fields_;
  std::function<void(const S&)> check_;
};

/// The typed struct S of a ParameterSet, rebuilt (S::fromParameters) only when the set's
/// revision changed: components call get() every frame, the struct is rebuilt once per edit.
template <class S>
class ParamCache {
 public:
  const S& get(const ParameterSet& p) {
    if (!valid_ || revision_ != p.revision()) {
      value_ = S::fromParameters(p);
      revision_ = p.revision();
      valid_ = true;
    }
    return value_;
  }

 private:
  S value_{};
  std::uint64_t revision_ = 0;
  bool valid_ = false;
};

}  // namespace gw
