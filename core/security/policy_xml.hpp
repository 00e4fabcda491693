#pragma once
// The two access-control documents of DDS Security 1.1 (OMG formal/18-04-01, 9.4.1),
// as SROS2 writes them:
//  - governance (9.4.1.2): one rule for domains 0..230 -- unauthenticated participants
//    refused, join access control on, discovery and liveliness messages encrypted, RTPS
//    messages signed, and for every topic ("*") read/write access control with metadata
//    and data encrypted (AES-GCM with its authentication tag: signed and encrypted);
//  - permissions (9.4.1.3): one grant for an identity (subject name), valid for its
//    certificate's period, allowing publish / subscribe on the given DDS topics
//    ("rt/robot1/cmd_vel"), everything else denied.
// Cyclone DDS 0.10's access-control plugin accepts domain ids up to 230 only (a larger
// id_range bound makes the file fail to parse), so the documents cover 0..230.
#include <string>
#include <vector>

namespace gw::sec {

inline constexpr int kMaxSecureDomainId = 230;

std::string governanceXml();

struct Grant {
  std::string name;                             ///< the enclave's path ("/grasp_workbench/robot")
  std::string subject_name;                     ///< "CN=/grasp_workbench/robot", as in its certificate
  std::string not_before, not_after;            ///< "YYYY-MM-DDTHH:MM:SS" (UTC)
  std::vector<std::string> publish, subscribe;  ///< DDS topic names or fnmatch patterns
};

std::string permissionsXml(const Grant& g);

/// A topic as the permissions name it: "/robot1/cmd_vel" -> "rt/robot1/cmd_vel" (ROS 2's
/// DDS mangling); DDS names ("rt/...", "rq/...", "rr/...", "ros_discovery_info") and
/// patterns with '*' unchanged. ParameterError for an empty name or one with characters
/// that cannot appear in XML text or a topic name.
std::string ddsTopicName(const std::string& topic);

}  // namespace gw::sec
