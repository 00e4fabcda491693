#pragma once
// DDS Security for the DDS benchmarks: a keystore made in a temporary folder (the test
// keystore of docs/security.md, core/security), one enclave per process, each allowed to
// publish and subscribe rt/* (the governance signs and encrypts everything).
#include <unistd.h>

#include <filesystem>
#include <string>

#include "middleware/dds_security.hpp"
#include "security/keystore.hpp"

namespace gw::bench {

/// Makes the keystore once (before any fork); returns its folder.
inline std::string benchKeystore() {
  static const std::string dir = [] {
    const std::string d =
        std::filesystem::temp_directory_path().string() + "/gw-bench-keystore-" + std::to_string(::getpid());
    std::filesystem::remove_all(d);
    sec::createKeystore(d);
    for (const char* e : {"/bench/a", "/bench/b"}) {
      sec::EnclaveSpec s;
      s.path = e;
      s.publish = {"rt/*"};
      s.subscribe = {"rt/*"};
      sec::addEnclave(d, s);
    }
    return d;
  }();
  return dir;
}

inline dds::LinkSecurity benchSecurity(const char* enclave) {
  dds::SecurityOptions o;
  o.keystore = benchKeystore();
  o.enclave = enclave;
  return dds::LinkSecurity::prepare(o);
}

}  // namespace gw::bench
