#pragma once
// One table per enum: the names of its values (as they appear in JSON files,
// parameter values, CLI options and messages), the parser and the list of
// choices, all read from the same entries. Declare a table next to the enum:
//
//   inline constexpr auto kGraspTypeTable = makeEnumTable<GraspType>(
//       "grasp_type", {{GraspType::Squeezing, "squeezing"}, {GraspType::Expansion, "expansion"}});
//   constexpr const auto& enumTable(GraspType) { return kGraspTypeTable; }
//
// and use enumName(e), parseEnum<E>(text) and enumChoices<E>() (found by ADL).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.hpp"

namespace gw {

template <class E>
struct EnumEntry {
  E value;
  const char* name;
};

template <class E, std::size_t N>
struct EnumTable {
  const char* what = "";  ///< what the values name (e.g. "threshold_method"), for error messages
  std::array<EnumEntry<E>, N> entries{};

  /// The name of `e`; "?" for a value outside the table.
  constexpr const char* name(E e) const {
    for (const auto& x : entries)
      if (x.value == e) return x.name;
    return "?";
  }
  /// True and `out` set when `s` is one of the names.
  constexpr bool tryParse(std::string_view s, E& out) const {
    for (const auto& x : entries)
      if (s == x.name) {
        out = x.value;
        return true;
      }
    return false;
  }
  /// The value named `s`; ParameterError "<what> = '<s>' is not one of {a, b}" otherwise.
  E parse(std::string_view s) const {
    E e{};
    if (!tryParse(s, e))
      throw ParameterError(std::string(what) + " = '" + std::string(s) + "' is not one of " + choicesText());
    return e;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> v;
    for (const auto& x : entries) v.emplace_back(x.name);
    return v;
  }
  /// "{a, b, c}".
  std::string choicesText() const {
    std::string s = "{";
    for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + std::string(entries[i].name);
    return s + "}";
  }
};

template <class E, std::size_t N>
constexpr EnumTable<E, N> makeEnumTable(const char* what, const EnumEntry<E> (&entries)[N]) {
  EnumTable<E, N> t;
  t.what = what;
  for (std::size_t i = 0; i < N; ++i) t.entries[i] = entries[i];
  return t;
}

/// The name of `e` from its enum's table.
template <class E>
const char* enumName(E e) {
  return enumTable(e).name(e);
}
/// The value named `s` (ParameterError naming the choices otherwise).
template <class E>
E parseEnum(std::string_view s) {
  return enumTable(E{}).parse(s);
}
/// Every name of the enum, in declaration order.
template <class E>
std::vector<std::string> enumChoices() {
  return enumTable(E{}).names();
}

}  // namespace gw
