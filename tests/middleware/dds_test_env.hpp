#pragma once
// Shared by the DDS tests: the shipped loopback-only configuration (never any other
// network traffic) and a DDS domain id per test (dds_domains.hpp), so parallel tests do
// not meet.
#include <cstdlib>
#include <string>

#include "dds_domains.hpp"
#include "support/test_support.hpp"

namespace gw::test {

/// Sets CYCLONEDDS_URI to samples/cyclonedds-local.xml and ROS_DOMAIN_ID to `domain`.
inline void useLoopbackDomain(int domain) {
  const std::string uri = "file://" + sourceDir() + "/samples/cyclonedds-local.xml";
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
}

}  // namespace gw::test
