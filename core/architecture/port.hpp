#pragma once
// Typed port names (thesis 3.1.2: components exchange data only through named, typed
// ports). A port is declared once as a constant, `Port<T>{"name"}`; components read,
// write and connect through the constant, so a misspelt name or a wrong type is a
// compile error, not a run-time "no such port".
//
//   inline constexpr Port<PerceptionResult> kLeftPerception{"left_perception"};
//   p.out(kLeftPerception, result);                    // Ports::out, T deduced
//   behavior.connect(at("perception", kLeftPerception), at("tracking", kLeftPerception));
#include <string>
#include <string_view>

namespace gw {

template <class T>
struct Port {
  using type = T;
  std::string_view name;
  constexpr explicit Port(std::string_view n) : name(n) {}
  std::string str() const { return std::string(name); }
};

/// One end of a connection: port `port` of child/component `component`, or, with an empty
/// component, the enclosing composite's own (external) port. Both ends of a connection
/// carry the same T.
template <class T>
struct PortRef {
  std::string component;
  Port<T> port;
  /// "component.port", or "port" for an external port.
  std::string path() const { return component.empty() ? port.str() : component + "." + port.str(); }
};

template <class T>
PortRef<T> at(std::string_view component, Port<T> port) {
  return PortRef<T>{std::string(component), port};
}
/// The enclosing composite's own port.
template <class T>
PortRef<T> external(Port<T> port) {
  return PortRef<T>{std::string(), port};
}

}  // namespace gw
