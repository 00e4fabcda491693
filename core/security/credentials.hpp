#pragma once
// The credentials of one enclave of a keystore (keystore.hpp), checked with OpenSSL
// before DDS Security gets them, so that a refusal names the file and the reason
// (Cyclone's plugins only say "validate_local_identity failed"):
//  - every file is there and parses (PEM certificates and key, S/MIME documents);
//  - cert.pem verifies against identity_ca.cert.pem at the current time (X.509 path
//    validation, RFC 5280 6.1: signature, validity period);
//  - key.pem is cert.pem's private key;
//  - governance.p7s and permissions.p7s are signed by permissions_ca.cert.pem;
//  - permissions.p7s grants something to cert.pem's subject, and that grant's validity
//    (DDS Security 1.1, 9.4.1.3: not_before .. not_after, UTC unless an offset is given)
//    holds now.
#include <string>

namespace gw::sec {

struct EnclaveFiles {
  std::string dir, cert, key, identity_ca, permissions_ca, governance, permissions;
};

/// The files of enclave `enclave_path` in `keystore` (paths only, nothing is read).
EnclaveFiles enclaveFiles(const std::string& keystore, const std::string& enclave_path);

struct CheckedEnclave {
  EnclaveFiles files;
  std::string subject;    ///< cert.pem's subject ("CN=/grasp_workbench/robot")
  std::string not_after;  ///< end of its validity ("YYYY-MM-DDTHH:MM:SS", UTC)
};

/// Throws InputError naming the first file that is missing, unreadable, expired (or not
/// yet valid: certificate or permissions), not signed by its CA, or not matching;
/// ParameterError for a bad path.
CheckedEnclave checkEnclave(const std::string& keystore, const std::string& enclave_path);

/// The content of an S/MIME document signed by `ca_pem_path`'s certificate, its
/// signature verified; InputError naming `p7s_path` otherwise.
std::string verifiedSmimeContent(const std::string& p7s_path, const std::string& ca_pem_path);

}  // namespace gw::sec
