#pragma once
// The component architecture of thesis ch. 3 (fig. 3.1-3.2).
//
// - A virtual *sensor* has an output and a parameter interface,
//   a *filter* has input, output and parameter interfaces,
//   an *actuator* has an input and a parameter interface.
// - Ports are named and typed. A component reads and writes only through its
//   Ports object, which maps port names to keys of the shared DataStore; the
//   mapping is fixed when the task is built, so a component never knows who
//   produces or consumes its data (thesis 3.1.2).
// - A CompositeFilter (a chain or branching graph of filters) is itself a
//   Filter; a behavior is such a composite (thesis 3.1.1).
#include <memory>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "architecture/data_store.hpp"
#include "architecture/port.hpp"
#include "common/parameters.hpp"

namespace gw {

enum class ComponentKind { Sensor, Filter, Actuator };

struct PortSpec {
  std::string name;
  std::type_index type;
  std::string description;
  bool optional = false;  ///< an optional input may be absent when process() runs

  template <class T>
  static PortSpec of(std::string name, std::string description, bool optional = false) {
    return PortSpec{std::move(name), std::type_index(typeid(T)), std::move(description), optional};
  }
  /// The spec of a declared port (port.hpp): its name and type from one place.
  template <class T>
  static PortSpec of(Port<T> port, std::string description, bool optional = false) {
    return of<T>(port.str(), std::move(description), optional);
  }
};

/// The binding of a component's ports to keys of a DataStore.
class Ports {
 public:
  Ports(DataStore& store, std::map<std::string, std::string> input_keys,
        std::map<std::string, std::string> output_keys)
      : store_(store), in_(std::move(input_keys)), out_(std::move(output_keys)) {}

  template <class T>
  std::shared_ptr<const T> in(const std::string& port) const {
    return store_.get<T>(inputKey(port));
  }
  template <class T>
  std::shared_ptr<const T> requireIn(const std::string& port) const {
    return store_.require<T>(inputKey(port));
  }
  template <class T>
  void out(const std::string& port, std::shared_ptr<const T> v) {
    store_.put<T>(outputKey(port), std::move(v));
  }
  template <class T>
  void out(const std::string& port, T v) {
    store_.put<T>(outputKey(port), std::move(v));
  }
  // The same through declared ports (port.hpp): the type comes with the name.
  template <class T>
  std::shared_ptr<const T> in(Port<T> port) const {
    return in<T>(port.str());
  }
  template <class T>
  std::shared_ptr<const T> requireIn(Port<T> port) const {
    return requireIn<T>(port.str());
  }
  template <class T>
  void out(Port<T> port, std::type_identity_t<std::shared_ptr<const T>> v) {
    out<T>(port.str(), std::move(v));
  }
  template <class T>
  void out(Port<T> port, std::type_identity_t<T> v) {
    out<T>(port.str(), std::move(v));
  }
  const std::string& inputKey(const std::string& port) const;
  const std::string& outputKey(const std::string& port) const;
  DataStore& store() { return store_; }

 private:
  DataStore& store_;
  std::map<std::string, std::string> in_, out_;
};

class Component {
 public:
  explicit Component(std::string name) : name_(std::move(name)) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }
  virtual ComponentKind kind() const = 0;
  virtual std::vector<PortSpec> inputs() const { return {}; }
  virtual std::vector<PortSpec> outputs() const { return {}; }

  ParameterSet& parameters() { return params_; }
  const ParameterSet& parameters() const { return params_; }

  /// One step: read inputs, compute, write outputs.
  virtual void process(Ports& ports) = 0;
  /// Forget internal state (tracking windows, previous frames...).
  virtual void reset() {}

 protected:
  ParameterSet params_;

 private:
  std::string name_;
};

class Sensor : public Component {
 public:
  using Component::Component;
  ComponentKind kind() const final { return ComponentKind::Sensor; }
  std::vector<PortSpec> inputs() const final { return {}; }
};

class Filter : public Component {
 public:
  using Component::Component;
  ComponentKind kind() const override { return ComponentKind::Filter; }
};

class Actuator : public Component {
 public:
  using Component::Component;
  ComponentKind kind() const final { return ComponentKind::Actuator; }
  std::vector<PortSpec> outputs() const final { return {}; }
};

/// A chain or branching graph of filters that is itself a filter. Children are
/// run in the order they were added (which must be a topological order).
/// Internal data lives in the parent store under "<composite>/<child>/<port>"
/// unless connected to another child's port or to an external port.
class CompositeFilter : public Filter {
 public:
  using Filter::Filter;

  /// Declares an external port of the composite.
  void addInput(PortSpec spec) { inputs_.push_back(std::move(spec)); }
  void addOutput(PortSpec spec) { outputs_.push_back(std::move(spec)); }

  /// Adds a child; returns it for further configuration. Its parameters are
  /// exposed in the composite's parameter set (names must be unique).
  Filter& add(std::unique_ptr<Filter> child);
  /// Connects "child.port" or "port" (an external input of the composite) to "child.port"
  /// (an input of a child) or to an external output "port".
  void connect(const std::string& from, const std::string& to);
  /// The same through declared ports: both ends must carry the same type.
  template <class T>
  void connect(const PortRef<T>& from, const PortRef<T>& to) {
    connect(from.path(), to.path());
  }

  std::vector<PortSpec> inputs() const override { return inputs_; }
  std::vector<PortSpec> outputs() const override { return outputs_; }
  void process(Ports& ports) override;
  void reset() override;

  const std::vector<std::unique_ptr<Filter>>& children() const { return children_; }
  /// Copies the composite's parameter values down to the children (called by process()
  /// when the composite's parameters changed since the last copy).
  void pushParameters();

 private:
  std::vector<PortSpec> inputs_, outputs_;
  std::vector<std::unique_ptr<Filter>> children_;
  std::vector<std::pair<std::string, std::string>> links_;
  std::uint64_t pushed_revision_ = 0;  ///< revision of params_ last pushed (0: never)
};

/// A task: sensors, one behavior and actuators connected through a DataStore
/// (thesis fig. 3.2, 3.5). Connections are fixed when the task is built.
class Task {
 public:
  Sensor& addSensor(std::unique_ptr<Sensor> s);
  void setBehavior(std::unique_ptr<Filter> behavior);
  Actuator& addActuator(std::unique_ptr<Actuator> a);
  /// Connects "component.port" (output) to "component.port" (input).
  void connect(const std::string& from, const std::string& to);
  /// The same through declared ports: both ends must carry the same type.
  template <class T>
  void connect(const PortRef<T>& from, const PortRef<T>& to) {
    connect(from.path(), to.path());
  }
  /// Checks that every required input is connected to an output of the same type.
  void validate() const;
  /// Runs sensors, the behavior, then actuators, once.
  void step();
  void reset();

  DataStore& store() { return store_; }
  const DataStore& store() const { return store_; }
  Filter* behavior() { return behavior_.get(); }
  const std::vector<std::unique_ptr<Sensor>>& sensors() const { return sensors_; }
  const std::vector<std::unique_ptr<Actuator>>& actuators() const { return actuators_; }
  /// The ports component `c` of this task sees (its wiring into the store), e.g. to run
  /// one actuator again outside step().
  Ports portsOf(Component& c);

 private:
  Component* find(const std::string& name) const;

  DataStore store_;
  std::vector<std::unique_ptr<Sensor>> sensors_;
  std::unique_ptr<Filter> behavior_;
  std::vector<std::unique_ptr<Actuator>> actuators_;
  std::map<std::string, std::string> input_key_;  ///< "comp.port" -> store key
};

}  // namespace gw
