#pragma once
// A DDS Security keystore in SROS2's layout (ros2 security create_keystore /
// create_enclave), so ROS 2 nodes with enclaves of the same keystore interoperate:
//
//   DIR/public/ca.cert.pem              the CA (identity and permissions CA at once);
//          identity_ca.cert.pem, permissions_ca.cert.pem -> ca.cert.pem (symlinks)
//   DIR/private/ca.key.pem              its key (0600, folder 0700; symlinks as above)
//   DIR/enclaves/governance.xml, .p7s   the governance (policy_xml.hpp), signed
//   DIR/enclaves/<path>/                one per node ("/grasp_workbench/robot"):
//          cert.pem, key.pem (0600)     its identity, subject CN=<path>, signed by the CA
//          identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s  (copies)
//          permissions.xml, permissions.p7s  what it may publish and subscribe, signed
//
// Every file is written atomically (common/file_io.hpp); keys are never readable by
// others, not even while being written.
#include <string>
#include <vector>

namespace gw::sec {

/// Creates the CA, its key and the signed governance in `dir` (created if needed).
/// InputError when `dir` already holds a keystore's CA (it is never overwritten).
void createKeystore(const std::string& dir, double ca_valid_days = 3650);

struct EnclaveSpec {
  std::string path;                       ///< "/grasp_workbench/controller": '/'-separated [A-Za-z0-9_]
  std::vector<std::string> publish;       ///< topics (ROS "/robot1/cmd_vel" or DDS "rt/...")
  std::vector<std::string> subscribe;     ///< likewise
  double valid_days = 365;                ///< certificate and permissions (0: expired at once)
  long long not_before_offset_s = -3600;  ///< start of validity relative to now
};

/// Issues the enclave's key, certificate and signed permissions (replacing an existing
/// enclave of that path). InputError when `dir` is not a keystore; ParameterError for a
/// bad path or topic.
void addEnclave(const std::string& dir, const EnclaveSpec& spec);

/// DIR/enclaves/<path> of an enclave; ParameterError for a bad path.
std::string enclaveDir(const std::string& keystore, const std::string& enclave_path);

/// The topics SROS2 lets every ROS 2 node use (discovery information), added to each
/// enclave's publish and subscribe lists.
inline const char* const kRosDiscoveryTopic = "ros_discovery_info";

}  // namespace gw::sec
