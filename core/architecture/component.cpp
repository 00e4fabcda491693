#include "architecture/component.hpp"

#include <set>

namespace gw {

std::vector<std::string> DataStore::keys() const {
  std::vector<std::string> k;
  for (const auto& [key, slot] : slots_) k.push_back(key);
  return k;
}

const std::string& Ports::inputKey(const std::string& port) const {
  auto it = in_.find(port);
  if (it == in_.end()) throw WiringError("input port '" + port + "' is not connected");
  return it->second;
}

const std::string& Ports::outputKey(const std::string& port) const {
  auto it = out_.find(port);
  if (it == out_.end()) throw WiringError("output port '" + port + "' is not declared");
  return it->second;
}

namespace {
std::pair<std::string, std::string> splitRef(const std::string& ref) {
  auto dot = ref.find('.');
  if (dot == std::string::npos) return {"", ref};
  return {ref.substr(0, dot), ref.substr(dot + 1)};
}

bool hasPort(const std::vector<PortSpec>& ports, const std::string& name) {
  for (const auto& p : ports)
    if (p.name == name) return true;
  return false;
}
}  // namespace

Filter& CompositeFilter::add(std::unique_ptr<Filter> child) {
  for (const auto& c : children_)
    if (c->name() == child->name())
      throw WiringError("composite '" + name() + "' has two children named '" + child->name() + "'");
  params_.merge(child->parameters());
  children_.push_back(std::move(child));
  return *children_.back();
}

void CompositeFilter::connect(const std::string& from, const std::string& to) {
  links_.emplace_back(from, to);
}

void CompositeFilter::pushParameters() {
  for (auto& c : children_)
    for (const auto& s : c->parameters().specs()) c->parameters().set(s.name, params_.value(s.name));
  pushed_revision_ = params_.revision();
}

void CompositeFilter::process(Ports& ports) {
  if (pushed_revision_ != params_.revision()) pushParameters();
  // Key of each child's output.
  std::map<std::string, std::string> out_key;  // "child.port" -> key
  for (auto& c : children_)
    for (const auto& o : c->outputs())
      out_key[c->name() + "." + o.name] = name() + "/" + c->name() + "/" + o.name;
  for (const auto& [from, to] : links_) {
    auto [tc, tp] = splitRef(to);
    if (tc.empty() && out_key.count(from)) out_key[from] = ports.outputKey(tp);
  }
  for (auto& c : children_) {
    std::map<std::string, std::string> in, out;
    for (const auto& i : c->inputs()) {
      const std::string ref = c->name() + "." + i.name;
      for (const auto& [from, to] : links_) {
        if (to != ref) continue;
        auto [fc, fp] = splitRef(from);
        if (fc.empty())
          in[i.name] = ports.inputKey(fp);
        else if (out_key.count(from))
          in[i.name] = out_key[from];
        else
          throw WiringError("composite '" + name() + "': unknown source '" + from + "'");
      }
      if (!in.count(i.name) && !i.optional)
        throw WiringError("composite '" + name() + "': input '" + ref + "' is not connected");
      if (!in.count(i.name)) in[i.name] = name() + "/unconnected/" + ref;
    }
    for (const auto& o : c->outputs()) out[o.name] = out_key[c->name() + "." + o.name];
    Ports child_ports(ports.store(), in, out);
    c->process(child_ports);
  }
}

void CompositeFilter::reset() {
  for (auto& c : children_) c->reset();
}

Sensor& Task::addSensor(std::unique_ptr<Sensor> s) {
  sensors_.push_back(std::move(s));
  return *sensors_.back();
}

void Task::setBehavior(std::unique_ptr<Filter> behavior) { behavior_ = std::move(behavior); }

Actuator& Task::addActuator(std::unique_ptr<Actuator> a) {
  actuators_.push_back(std::move(a));
  return *actuators_.back();
}

Component* Task::find(const std::string& name) const {
  for (const auto& s : sensors_)
    if (s->name() == name) return s.get();
  if (behavior_ && behavior_->name() == name) return behavior_.get();
  for (const auto& a : actuators_)
    if (a->name() == name) return a.get();
  return nullptr;
}

void Task::connect(const std::string& from, const std::string& to) {
  auto [fc, fp] = splitRef(from);
  auto [tc, tp] = splitRef(to);
  Component* src = find(fc);
  Component* dst = find(tc);
  if (!src) throw WiringError("task: no component named '" + fc + "'");
  if (!dst) throw WiringError("task: no component named '" + tc + "'");
  const auto outs = src->outputs();
  const auto ins = dst->inputs();
  if (!hasPort(outs, fp)) throw WiringError("task: '" + fc + "' has no output '" + fp + "'");
  if (!hasPort(ins, tp)) throw WiringError("task: '" + tc + "' has no input '" + tp + "'");
  std::type_index ft = typeid(void), tt = typeid(void);
  for (const auto& p : outs)
    if (p.name == fp) ft = p.type;
  for (const auto& p : ins)
    if (p.name == tp) tt = p.type;
  if (ft != tt) throw WiringError("task: '" + from + "' and '" + to + "' have different types");
  input_key_[to] = from;
}

void Task::validate() const {
  auto check = [&](const Component& c) {
    for (const auto& i : c.inputs())
      if (!i.optional && !input_key_.count(c.name() + "." + i.name))
        throw WiringError("task: input '" + c.name() + "." + i.name + "' is not connected");
  };
  if (!behavior_) throw WiringError("task: no behavior");
  check(*behavior_);
  for (const auto& a : actuators_) check(*a);
}

Ports Task::portsOf(Component& c) {
  std::map<std::string, std::string> in, out;
  for (const auto& i : c.inputs()) {
    auto it = input_key_.find(c.name() + "." + i.name);
    in[i.name] = it != input_key_.end() ? it->second : c.name() + ".unconnected." + i.name;
  }
  for (const auto& o : c.outputs()) out[o.name] = c.name() + "." + o.name;
  return Ports(store_, in, out);
}

void Task::step() {
  for (auto& s : sensors_) {
    Ports p = portsOf(*s);
    s->process(p);
  }
  if (behavior_) {
    Ports p = portsOf(*behavior_);
    behavior_->process(p);
  }
  for (auto& a : actuators_) {
    Ports p = portsOf(*a);
    a->process(p);
  }
}

void Task::reset() {
  for (auto& s : sensors_) s->reset();
  if (behavior_) behavior_->reset();
  for (auto& a : actuators_) a->reset();
}

}  // namespace gw
