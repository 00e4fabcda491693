#include "middleware/dds_security.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "common/error.hpp"

#ifndef GW_DDS_SECURITY_PLUGIN_DIR
#define GW_DDS_SECURITY_PLUGIN_DIR ""
#endif

namespace gw::dds {
namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// The plugin library `name` ("dds_security_auth") as a path, or its bare name for the
/// loader's search path when the folder is unknown.
std::string plugin(const std::string& name) {
  const std::string dir = securityPluginDir();
  if (dir.empty()) return name;
  const std::string path = dir + "/lib" + name + ".so";
  if (!std::filesystem::exists(path))
    throw InputError(path, "missing: the DDS Security plugin (Debian package libddsc0debian)");
  return path;
}

}  // namespace

SecurityMode parseSecurityMode(const std::string& s) {
  const std::string l = lower(s);
  if (l == "enforce") return SecurityMode::Enforce;
  if (l == "permissive") return SecurityMode::Permissive;
  throw ParameterError("security mode '" + s + "': expected enforce or permissive");
}

SecurityOptions securityFromEnvironment() {
  SecurityOptions o;
  if (lower(env("ROS_SECURITY_ENABLE")) != "true") return o;
  o.keystore = env("ROS_SECURITY_KEYSTORE");
  o.enclave = env("ROS_SECURITY_ENCLAVE_OVERRIDE");
  const std::string strategy = env("ROS_SECURITY_STRATEGY");
  if (!strategy.empty()) o.mode = parseSecurityMode(strategy);
  return o;
}

std::string securityPluginDir() {
  const std::string over = env("GW_DDS_SECURITY_PLUGIN_DIR");
  return over.empty() ? std::string(GW_DDS_SECURITY_PLUGIN_DIR) : over;
}

LinkSecurity LinkSecurity::prepare(const SecurityOptions& opt) {
  LinkSecurity s;
  s.enclave_ = opt.enclave;
  if (opt.keystore.empty()) {
    s.why_not_ = "no keystore given";
    return s;
  }
  try {
    if (opt.enclave.empty())
      throw ParameterError("a keystore needs an enclave (--enclave /grasp_workbench/robot)");
    s.creds_ = sec::checkEnclave(opt.keystore, opt.enclave);
    for (const char* p : {"dds_security_auth", "dds_security_ac", "dds_security_crypto"}) plugin(p);
    s.secured_ = true;
  } catch (const Error& e) {
    if (opt.mode == SecurityMode::Enforce) throw;
    s.why_not_ = std::string("permissive: ") + e.what();
    s.creds_ = {};
  }
  return s;
}

std::string LinkSecurity::description() const {
  if (secured_)
    return "DDS Security: enclave " + enclave_ + " (" + creds_.subject + ", valid until " + creds_.not_after +
           " UTC), discovery, liveliness and data signed and encrypted";
  return "UNAUTHENTICATED link (" + why_not_ + "): anyone who reaches the DDS domain can read and command";
}

void LinkSecurity::applyTo(dds_qos_t* q) const {
  if (!secured_) return;
  const auto file = [](const std::string& p) { return "file:" + std::filesystem::absolute(p).string(); };
  const sec::EnclaveFiles& f = creds_.files;
  const struct {
    const char* name;
    std::string value;
  } props[] = {
      {"dds.sec.auth.library.path", plugin("dds_security_auth")},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", plugin("dds_security_crypto")},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", plugin("dds_security_ac")},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", file(f.identity_ca)},
      {"dds.sec.auth.identity_certificate", file(f.cert)},
      {"dds.sec.auth.private_key", file(f.key)},
      {"dds.sec.access.permissions_ca", file(f.permissions_ca)},
      {"dds.sec.access.governance", file(f.governance)},
      {"dds.sec.access.permissions", file(f.permissions)},
  };
  for (const auto& p : props) dds_qset_prop(q, p.name, p.value.c_str());
}

}  // namespace gw::dds
