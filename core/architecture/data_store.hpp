#pragma once
// Shared-memory data transmission (thesis 3.1.2, fig. 3.3): outputs are stored
// outside the component in a shared space, keyed by name; inputs are read from
// it. Values are held as std::shared_ptr<const T>, so an image written once is
// read by every consumer without a copy (cv::Mat inside is reference counted).
#include <any>
#include <map>
#include <memory>
#include <string>
#include <typeindex>
#include <vector>

#include "common/error.hpp"

namespace gw {

class DataStore {
 public:
  template <class T>
  void put(const std::string& key, std::shared_ptr<const T> value) {
    slots_[key] = Slot{std::type_index(typeid(T)), std::move(value), ++stamp_};
  }
  template <class T>
  void put(const std::string& key, T value) {
    put<T>(key, std::make_shared<const T>(std::move(value)));
  }

  /// Returns the value under `key`, or nullptr if nothing was written yet.
  /// Throws WiringError if the stored value has another type.
  template <class T>
  std::shared_ptr<const T> get(const std::string& key) const {
    auto it = slots_.find(key);
    if (it == slots_.end()) return nullptr;
    if (it->second.type != std::type_index(typeid(T)))
      throw WiringError("data '" + key + "' has type " + it->second.type.name() + ", not " +
                        typeid(T).name());
    return std::static_pointer_cast<const T>(it->second.value);
  }
  /// Like get() but throws WiringError if absent.
  template <class T>
  std::shared_ptr<const T> require(const std::string& key) const {
    auto v = get<T>(key);
    if (!v) throw WiringError("data '" + key + "' has not been produced");
    return v;
  }

  bool has(const std::string& key) const { return slots_.count(key) > 0; }
  void erase(const std::string& key) { slots_.erase(key); }
  void clear() { slots_.clear(); }
  /// A counter that grows with every put(): lets consumers detect fresh data.
  std::uint64_t stamp(const std::string& key) const {
    auto it = slots_.find(key);
    return it == slots_.end() ? 0 : it->second.stamp;
  }
  std::vector<std::string> keys() const;

 private:
  struct Slot {
    std::type_index type = std::type_index(typeid(void));
    std::shared_ptr<const void> value;
    std::uint64_t stamp = 0;
  };
  std::map<std::string, Slot> slots_;
  std::uint64_t stamp_ = 0;
};

}  // namespace gw
