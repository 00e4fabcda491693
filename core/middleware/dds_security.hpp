#pragma once
// DDS Security on a participant (OMG DDS Security 1.1 with Cyclone DDS's builtin
// plugins, shipped by Debian's libddsc0debian): authentication (PKI-DH, the enclave's
// certificate and key), access control (signed governance and permissions) and
// cryptography (AES-GCM), set through the participant's "dds.sec.*" QoS properties.
//
// The credentials are those of one enclave of a keystore in SROS2's layout
// (security/keystore.hpp), checked with OpenSSL first (security/credentials.hpp) so a
// refusal names the file and the reason.
//  - enforce (the default once a keystore is given): invalid credentials -> InputError,
//    the program does not start;
//  - permissive (ROS 2's ROS_SECURITY_STRATEGY=Permissive): invalid or missing
//    credentials -> the reason is kept and the participant joins unauthenticated.
// Without a keystore the link is unauthenticated (description() says so).
#include <string>

#include <dds/dds.h>

#include "security/credentials.hpp"

namespace gw::dds {

enum class SecurityMode { Enforce, Permissive };
/// "enforce" / "permissive" (case-insensitive, as ROS_SECURITY_STRATEGY); ParameterError otherwise.
SecurityMode parseSecurityMode(const std::string& s);

struct SecurityOptions {
  std::string keystore;  ///< keystore folder; empty: no security
  std::string enclave;   ///< enclave path ("/grasp_workbench/robot")
  SecurityMode mode = SecurityMode::Enforce;
};

/// ROS 2's environment: ROS_SECURITY_KEYSTORE, ROS_SECURITY_ENCLAVE_OVERRIDE,
/// ROS_SECURITY_STRATEGY; a keystore only when ROS_SECURITY_ENABLE is "true".
SecurityOptions securityFromEnvironment();

/// What a participant uses: credentials checked, or none (with the reason).
class LinkSecurity {
 public:
  LinkSecurity() = default;  ///< unauthenticated
  /// Checks the enclave (enforce: InputError / ParameterError on invalid credentials;
  /// permissive: unauthenticated with the reason). No keystore: unauthenticated.
  static LinkSecurity prepare(const SecurityOptions& opt);

  bool secured() const { return secured_; }
  /// The certificate's subject ("CN=/grasp_workbench/robot"); empty when unauthenticated.
  const std::string& subject() const { return creds_.subject; }
  /// "DDS Security: enclave /x (CN=/x, valid until ...)" or "UNAUTHENTICATED link: ...".
  std::string description() const;
  /// Adds the dds.sec.* properties to a participant's QoS (nothing when unauthenticated).
  void applyTo(dds_qos_t* q) const;

 private:
  bool secured_ = false;
  std::string enclave_, why_not_;
  sec::CheckedEnclave creds_;
};

/// Where the DDS Security plugins are looked for (the folder of libdds_security_auth.so).
std::string securityPluginDir();

}  // namespace gw::dds
