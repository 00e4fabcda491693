#pragma once
// The public-key pieces of a DDS Security keystore, all made by OpenSSL's libcrypto:
// ECDSA P-256 keys (the curve of DDS Security 1.1, 9.3.2 "ECDSA-SHA256"), X.509 v3
// certificates signed with SHA-256, PEM encoding, and S/MIME signing of the governance
// and permissions documents (DDS Security 1.1, 9.4.1.2-3: S/MIME 3.2, detached
// signature, text/plain content -- what `openssl smime -sign -text` and SROS2 write).
#include <string>

#include "security/openssl_ptr.hpp"

namespace gw::sec {

/// A fresh ECDSA P-256 key pair. Throws Error with OpenSSL's message on failure.
PkeyPtr generateP256Key();

struct CertificateSpec {
  std::string common_name;                ///< subject CN (an enclave's path, e.g. "/grasp_workbench/robot")
  double valid_days = 365;                ///< notAfter = now + valid_days (0: expires at once)
  bool is_ca = false;                     ///< basicConstraints CA:TRUE, keyCertSign
  long long not_before_offset_s = -3600;  ///< notBefore = now + offset (default: an hour back, clock skew)
};

/// A certificate for `subject_key` signed by `issuer_key`; `issuer` nullptr: self-signed.
X509Ptr makeCertificate(const CertificateSpec& spec, EVP_PKEY* subject_key, X509* issuer,
                        EVP_PKEY* issuer_key);

std::string certificatePem(X509* cert);
/// PKCS#8 PEM, unencrypted (as SROS2 writes key.pem: the file's 0600 mode protects it).
std::string privateKeyPem(EVP_PKEY* key);

/// Parses PEM text read from `path`; InputError naming `path` when it is not one.
X509Ptr parseCertificatePem(const std::string& pem, const std::string& path);
PkeyPtr parsePrivateKeyPem(const std::string& pem, const std::string& path);

/// `document` signed as S/MIME (multipart/signed, detached, text/plain) by `signer`.
std::string smimeSign(const std::string& document, X509* signer, EVP_PKEY* key);

/// An ASN.1 time as "YYYY-MM-DDTHH:MM:SS" (UTC), the form of the permissions' validity.
std::string isoTime(const ASN1_TIME* t);
/// The subject as one line ("CN=/grasp_workbench/robot").
std::string subjectText(X509* cert);

}  // namespace gw::sec
