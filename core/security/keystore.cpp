#include "security/keystore.hpp"

#include <sys/stat.h>

#include <cctype>
#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "security/pki.hpp"
#include "security/policy_xml.hpp"

namespace gw::sec {
namespace fs = std::filesystem;
namespace {

const char* kCaCert = "public/ca.cert.pem";
const char* kCaKey = "private/ca.key.pem";

void makeDirs(const fs::path& d, fs::perms perms) {
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw InputError(d.string(), "cannot create folder: " + ec.message());
  fs::permissions(d, perms, ec);
  if (ec) throw InputError(d.string(), "cannot set its permissions: " + ec.message());
}

/// A symlink `link` -> `target` (a name in the same folder), replacing an old one.
void symlinkTo(const fs::path& link, const std::string& target) {
  std::error_code ec;
  fs::remove(link, ec);
  fs::create_symlink(target, link, ec);
  if (ec) throw InputError(link.string(), "cannot create symlink: " + ec.message());
}

void checkEnclavePath(const std::string& p) {
  const auto bad = [&](const std::string& why) {
    throw ParameterError("enclave path '" + p + "': " + why + " (e.g. /grasp_workbench/robot)");
  };
  if (p.size() < 2 || p[0] != '/') bad("must start with '/' and name a node");
  for (std::size_t i = 1; i < p.size(); ++i) {
    const char c = p[i];
    if (c == '/' && (p[i - 1] == '/' || i + 1 == p.size())) bad("empty component");
    if (c != '/' && c != '_' && !std::isalnum(static_cast<unsigned char>(c)))
      bad("letters, digits, _ and / only");
  }
}

std::vector<std::string> withDiscovery(const std::vector<std::string>& topics) {
  std::vector<std::string> v;
  for (const auto& t : topics) v.push_back(ddsTopicName(t));
  v.push_back(kRosDiscoveryTopic);
  return v;
}

}  // namespace

std::string enclaveDir(const std::string& keystore, const std::string& enclave_path) {
  checkEnclavePath(enclave_path);
  return (fs::path(keystore) / "enclaves" / enclave_path.substr(1)).string();
}

void createKeystore(const std::string& dir, double ca_valid_days) {
  const fs::path root(dir);
  if (fs::exists(root / kCaCert))
    throw InputError((root / kCaCert).string(), "already a keystore's CA (never overwritten)");
  makeDirs(root / "public", fs::perms(0755));
  makeDirs(root / "private", fs::perms(0700));
  makeDirs(root / "enclaves", fs::perms(0755));
  PkeyPtr key = generateP256Key();
  CertificateSpec spec;
  spec.common_name = "grasp_workbench keystore CA";
  spec.valid_days = ca_valid_days;
  spec.is_ca = true;
  X509Ptr ca = makeCertificate(spec, key.get(), nullptr, key.get());
  writeFileAtomic((root / kCaKey).string(), privateKeyPem(key.get()), 0600);
  writeFileAtomic((root / kCaCert).string(), certificatePem(ca.get()));
  for (const char* role : {"identity_ca", "permissions_ca"}) {
    symlinkTo(root / "public" / (std::string(role) + ".cert.pem"), "ca.cert.pem");
    symlinkTo(root / "private" / (std::string(role) + ".key.pem"), "ca.key.pem");
  }
  const std::string gov = governanceXml();
  writeFileAtomic((root / "enclaves/governance.xml").string(), gov);
  writeFileAtomic((root / "enclaves/governance.p7s").string(), smimeSign(gov, ca.get(), key.get()));
}

void addEnclave(const std::string& dir, const EnclaveSpec& e) {
  const fs::path root(dir);
  const fs::path out = enclaveDir(dir, e.path);
  const std::string ca_path = (root / kCaCert).string(), key_path = (root / kCaKey).string();
  if (!fs::exists(ca_path)) throw InputError(ca_path, "missing: not a keystore (grasp-cli keystore create)");
  X509Ptr ca = parseCertificatePem(readTextFile(ca_path), ca_path);
  PkeyPtr ca_key = parsePrivateKeyPem(readTextFile(key_path), key_path);
  if (!(e.valid_days >= 0 && std::isfinite(e.valid_days))) throw ParameterError("--days must be >= 0");
  Grant g;
  g.name = e.path;
  g.subject_name = "CN=" + e.path;
  g.publish = withDiscovery(e.publish);
  g.subscribe = withDiscovery(e.subscribe);
  const std::string gov_path = (root / "enclaves/governance.p7s").string();
  const std::string gov = readTextFile(gov_path);

  PkeyPtr key = generateP256Key();
  CertificateSpec spec;
  spec.common_name = e.path;
  spec.valid_days = e.valid_days;
  spec.not_before_offset_s = e.not_before_offset_s;
  X509Ptr cert = makeCertificate(spec, key.get(), ca.get(), ca_key.get());
  g.not_before = isoTime(X509_get0_notBefore(cert.get()));
  g.not_after = isoTime(X509_get0_notAfter(cert.get()));
  const std::string perm = permissionsXml(g);

  makeDirs(out, fs::perms(0755));
  const auto at = [&](const char* name) { return (out / name).string(); };
  writeFileAtomic(at("key.pem"), privateKeyPem(key.get()), 0600);
  writeFileAtomic(at("cert.pem"), certificatePem(cert.get()));
  writeFileAtomic(at("identity_ca.cert.pem"), certificatePem(ca.get()));
  writeFileAtomic(at("permissions_ca.cert.pem"), certificatePem(ca.get()));
  writeFileAtomic(at("governance.p7s"), gov);
  writeFileAtomic(at("permissions.xml"), perm);
  writeFileAtomic(at("permissions.p7s"), smimeSign(perm, ca.get(), ca_key.get()));
}

}  // namespace gw::sec
