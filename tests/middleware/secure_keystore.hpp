#pragma once
// A keystore for the DDS Security tests, made once per test program by the real
// grasp-cli (keystore create / add-enclave): a robot, two controllers, a viewer (may read
// the robot's topics, may not publish cmd_vel) and an expired controller (--days 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "support/test_support.hpp"

namespace gw::test {

inline const std::string& secureKeystore() {
  static const std::string dir = [] {
    const std::string d = tempDir() + "/dds-keystore";
    std::filesystem::remove_all(d);
    auto run = [&](std::vector<std::string> args, const std::string& log) {
      args.insert(args.begin(), GW_CLI_PATH);
      ChildProcess p(args, d + "-" + log + ".txt");
      EXPECT_EQ(p.wait(60), 0) << p.output();
    };
    run({"keystore", "create", d}, "create");
    run({"keystore", "add-enclave", d, "/gw/robot", "--role", "robot"}, "robot");
    run({"keystore", "add-enclave", d, "/gw/controller", "--role", "controller"}, "controller");
    run({"keystore", "add-enclave", d, "/gw/controller2", "--role", "controller"}, "controller2");
    run({"keystore", "add-enclave", d, "/gw/viewer", "--role", "viewer"}, "viewer");
    run({"keystore", "add-enclave", d, "/gw/expired", "--role", "controller", "--days", "0"}, "expired");
    return d;
  }();
  return dir;
}

/// grasp-robot / grasp-cli arguments for enclave `enclave` of the test keystore.
inline std::vector<std::string> enclaveArgs(const std::string& enclave) {
  return {"--keystore", secureKeystore(), "--enclave", enclave};
}

inline std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Waits (at most timeout_s) until `p`'s output contains `text`.
inline bool waitForOutput(const ChildProcess& p, const std::string& text, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (p.output().find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace gw::test
