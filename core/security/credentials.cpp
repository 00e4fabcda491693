#include "security/credentials.hpp"

#include <openssl/pem.h>

#include <ctime>
#include <filesystem>
#include <optional>
#include <regex>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "security/keystore.hpp"
#include "security/pki.hpp"

namespace gw::sec {
namespace {

namespace fs = std::filesystem;

X509Ptr readCert(const std::string& path) { return parseCertificatePem(readTextFile(path), path); }

StorePtr storeOf(X509* ca) {
  StorePtr s(X509_STORE_new());
  if (!s || !X509_STORE_add_cert(s.get(), ca))
    throw Error("cannot build a certificate store: " + opensslErrors());
  return s;
}

/// X.509 path validation of `cert` against `ca` now; the reason when it fails.
void verifyIdentity(X509* cert, const std::string& cert_path, X509* ca, const std::string& ca_path) {
  StorePtr store = storeOf(ca);
  StoreCtxPtr ctx(X509_STORE_CTX_new());
  if (!ctx || !X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr))
    throw Error("cannot verify a certificate: " + opensslErrors());
  if (X509_verify_cert(ctx.get()) == 1) return;
  const int err = X509_STORE_CTX_get_error(ctx.get());
  std::string why = X509_verify_cert_error_string(err);
  if (err == X509_V_ERR_CERT_HAS_EXPIRED)
    why = "expired on " + isoTime(X509_get0_notAfter(cert)) + " UTC";
  else if (err == X509_V_ERR_CERT_NOT_YET_VALID)
    why = "not valid before " + isoTime(X509_get0_notBefore(cert)) + " UTC";
  else if (err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY || err == X509_V_ERR_CERT_SIGNATURE_FAILURE)
    why = "not signed by the identity CA " + ca_path + " (" + why + ")";
  throw InputError(cert_path, "certificate refused: " + why);
}

/// Seconds since the epoch of an XML Schema dateTime ("2027-12-24T20:40:00", with optional
/// fraction and "Z" / "+hh:mm" / "-hh:mm"; none means UTC, as Cyclone DDS reads it);
/// nullopt when it is not one.
std::optional<long long> epochSecondsOf(const std::string& t) {
  static const std::regex re(R"((\d{4})-(\d\d)-(\d\d)T(\d\d):(\d\d):(\d\d)(\.\d+)?(Z|([+-])(\d\d):(\d\d))?)");
  std::smatch m;
  if (!std::regex_match(t, m, re)) return std::nullopt;
  std::tm tm{};
  tm.tm_year = std::stoi(m[1]) - 1900;
  tm.tm_mon = std::stoi(m[2]) - 1;
  tm.tm_mday = std::stoi(m[3]);
  tm.tm_hour = std::stoi(m[4]);
  tm.tm_min = std::stoi(m[5]);
  tm.tm_sec = std::stoi(m[6]);
  long long t_s = timegm(&tm);
  if (m[9].matched) t_s -= (m[9] == "-" ? -1 : 1) * (std::stoll(m[10]) * 3600 + std::stoll(m[11]) * 60);
  return t_s;
}

/// The validity of the grant of `subject` in the permissions text (DDS Security 1.1,
/// 9.4.1.3.2.2): InputError naming `path` when it ended or has not begun.
void checkGrantValidity(const std::string& perm, const std::string& subject, const std::string& path) {
  const std::size_t at = perm.find("<subject_name>" + subject + "</subject_name>");
  const auto field = [&](const std::string& name) {
    const std::size_t b = perm.find("<" + name + ">", at), e = perm.find("</" + name + ">", at);
    if (b == std::string::npos || e == std::string::npos || e < b)
      throw InputError(path, "the grant of " + subject + " has no <" + name + ">");
    const std::size_t from = b + name.size() + 2;
    return perm.substr(from, e - from);
  };
  const std::string not_before = field("not_before"), not_after = field("not_after");
  const std::optional<long long> begin_s = epochSecondsOf(not_before), end_s = epochSecondsOf(not_after);
  if (!begin_s || !end_s)
    throw InputError(path, "validity '" + not_before + "'..'" + not_after + "' is not a date and time");
  const long long now_s = std::time(nullptr);
  if (now_s > *end_s) throw InputError(path, "permissions refused: expired on " + not_after);
  if (now_s < *begin_s) throw InputError(path, "permissions refused: not valid before " + not_before);
}

}  // namespace

EnclaveFiles enclaveFiles(const std::string& keystore, const std::string& enclave_path) {
  EnclaveFiles f;
  f.dir = enclaveDir(keystore, enclave_path);
  const auto at = [&](const char* n) { return (fs::path(f.dir) / n).string(); };
  f.cert = at("cert.pem");
  f.key = at("key.pem");
  f.identity_ca = at("identity_ca.cert.pem");
  f.permissions_ca = at("permissions_ca.cert.pem");
  f.governance = at("governance.p7s");
  f.permissions = at("permissions.p7s");
  return f;
}

std::string verifiedSmimeContent(const std::string& p7s_path, const std::string& ca_pem_path) {
  X509Ptr ca = readCert(ca_pem_path);
  const std::string text = readTextFile(p7s_path);
  BioPtr in = memBio(text);
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(in.get(), &content));
  BioPtr content_owner(content);
  if (!p7) throw InputError(p7s_path, "not an S/MIME signed document (" + opensslErrors() + ")");
  StorePtr store = storeOf(ca.get());
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    throw InputError(p7s_path, "signature refused: not signed by the permissions CA " + ca_pem_path + " (" +
                                   opensslErrors() + ")");
  return bioText(out.get());
}

CheckedEnclave checkEnclave(const std::string& keystore, const std::string& enclave_path) {
  CheckedEnclave c;
  c.files = enclaveFiles(keystore, enclave_path);
  const EnclaveFiles& f = c.files;
  if (!fs::is_directory(f.dir))
    throw InputError(f.dir, "missing: no enclave " + enclave_path + " in keystore " + keystore +
                                " (grasp-cli keystore add-enclave)");
  for (const std::string* p :
       {&f.cert, &f.key, &f.identity_ca, &f.permissions_ca, &f.governance, &f.permissions})
    if (!fs::exists(*p)) throw InputError(*p, "missing");
  X509Ptr cert = readCert(f.cert), ca = readCert(f.identity_ca);
  PkeyPtr key = parsePrivateKeyPem(readTextFile(f.key), f.key);
  verifyIdentity(cert.get(), f.cert, ca.get(), f.identity_ca);
  if (X509_check_private_key(cert.get(), key.get()) != 1)
    throw InputError(f.key, "is not the private key of " + f.cert);
  verifiedSmimeContent(f.governance, f.permissions_ca);
  const std::string perm = verifiedSmimeContent(f.permissions, f.permissions_ca);
  c.subject = subjectText(cert.get());
  c.not_after = isoTime(X509_get0_notAfter(cert.get()));
  if (perm.find("<subject_name>" + c.subject + "</subject_name>") == std::string::npos)
    throw InputError(f.permissions, "grants nothing to " + c.subject + " (the subject of " + f.cert + ")");
  checkGrantValidity(perm, c.subject, f.permissions);
  return c;
}

}  // namespace gw::sec
