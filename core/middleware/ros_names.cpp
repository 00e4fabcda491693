#include "middleware/ros_names.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include "gw_local_config.hpp"
#include "middleware/dds_entity.hpp"

namespace gw::dds {

std::string rosTopic(const std::string& ros_name) {
  std::string n = ros_name;
  if (!n.empty() && n[0] == '/') n.erase(0, 1);
  if (n.empty()) throw DdsError("empty ROS topic name '" + ros_name + "'");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const char c = n[i];
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/';
    if (!ok || (c == '/' && (i + 1 == n.size() || n[i + 1] == '/')))
      throw DdsError("invalid ROS topic name '" + ros_name + "' (letters, digits, _ and single / only)");
  }
  return "rt/" + n;
}

int rosDomainId() {
  const char* v = std::getenv("ROS_DOMAIN_ID");
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long d = std::strtol(v, &end, 10);
  if (*end != '\0' || d < 0 || d > 232)
    throw DdsError(std::string("ROS_DOMAIN_ID='") + v + "' is not a domain id in 0..232");
  return static_cast<int>(d);
}

std::string useLocalConfigUnlessSet() {
  const char* v = std::getenv("CYCLONEDDS_URI");
  if (v && *v) return std::string("CYCLONEDDS_URI=") + v;
  setenv("CYCLONEDDS_URI", kLocalConfigXml, 1);
  return "loopback only (samples/cyclonedds-local.xml)";
}

builtin_interfaces_msg_dds__Time_ toTime(double t_s) {
  const long long ns = std::llround(t_s * 1e9);
  long long sec = ns / 1000000000LL, rem = ns % 1000000000LL;
  if (rem < 0) {
    rem += 1000000000LL;
    --sec;
  }
  return {static_cast<int32_t>(sec), static_cast<uint32_t>(rem)};
}

double toSeconds(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + t.nanosec * 1e-9; }

double wallTimeS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace gw::dds
