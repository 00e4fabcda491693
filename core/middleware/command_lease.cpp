#include "middleware/command_lease.hpp"

namespace gw::dds {

bool CommandLease::admit(const std::string& key, const std::string& who) {
  if (key.empty()) return false;  // a writer no longer matched
  if (key_.empty()) {
    key_ = key;
    holder_ = who;
    return true;
  }
  if (key == key_) return true;
  ++refused_;
  last_refused_ = who;
  return false;
}

void CommandLease::release(const std::string& why) {
  key_.clear();
  holder_.clear();
  last_release_ = why;
}

}  // namespace gw::dds
