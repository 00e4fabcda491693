// DDS Security on the robot link (docs/security.md), two processes on loopback, each test
// in its own DDS domain; waits are bounded, never timed assertions. The robot runs with
// the robot enclave of the test keystore (secure_keystore.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/port_codecs.hpp"
#include "secure_keystore.hpp"
#include "security/keystore.hpp"

namespace secure_link_test {

using gw::test::ChildProcess;
using gw::test::concat;
using gw::test::enclaveArgs;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";

std::vector<std::string> secureRobot() { return concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/robot")); }

/// The topics of the publications of other participants that `p` discovered (DDS's
/// built-in DCPSPublication topic).
std::vector<std::string> othersPublications(const gw::dds::Participant& p) {
  dds_guid_t own;
  gw::dds::check(dds_get_guid(p.handle(), &own), "dds_get_guid");
  const dds_entity_t r = dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  gw::dds::check(r, "DCPSPublication reader");
  std::vector<std::string> topics;
  void* samples[64] = {};
  dds_sample_info_t infos[64];
  const dds_return_t n = dds_take(r, samples, infos, 64, 64);
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (infos[i].valid_data && std::memcmp(&e->participant_key, &own, sizeof own) != 0)
      topics.emplace_back(e->topic_name);
  }
  if (n > 0) dds_return_loan(r, samples, n);
  dds_delete(r);
  return topics;
}

// A plain participant (this test process, no security) on the robot's domain: it matches
// nothing and discovers none of the robot's publications (discovery is protected), its
// commands never reach the robot and it receives no image.
TEST(SecureLink, AnUnauthenticatedParticipantCanNeitherDiscoverNorMoveTheRobotNorSeeItsImages) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureUnauthenticated);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(secureRobot(), dir + "/robot212.txt");
  ASSERT_TRUE(gw::test::waitForOutput(robot, "idle: no command yet", 30)) << robot.output();
  EXPECT_NE(robot.output().find("DDS Security: enclave /gw/robot (CN=/gw/robot"), std::string::npos);
  using namespace gw::dds;
  Participant p(gw::test::domain::kSecureUnauthenticated);
  Writer cmd(p, &geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel", QosProfile::Commands);
  Reader image(p, &sensor_msgs_msg_dds__Image__desc, "rt/robot1/left/image_raw", QosProfile::SensorData);
  int images = 0;
  for (int i = 0; i < 100; ++i) {  // 3 s: the robot publishes 90 frames meanwhile
    auto h = toMsg(gw::VelocityScrew::fourDof(0.01, 0, 0, 0), i, "end_effector");
    cmd.write(&h.msg);
    image.waitForData(0.03);
    images += image.take([](const void*, const dds_sample_info_t&) {});
  }
  EXPECT_EQ(cmd.matchedReaders(), 0u);
  EXPECT_EQ(image.matchedWriters(), 0u);
  EXPECT_EQ(images, 0);
  // The secured robot publishes pose, status and two images meanwhile; none is discovered.
  const std::vector<std::string> seen = othersPublications(p);
  EXPECT_TRUE(seen.empty()) << seen.size() << " publications discovered, first " << seen.front();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  EXPECT_EQ(robot.output().find("moving"), std::string::npos) << robot.output();
}

// The viewer enclave may read the robot's topics but its permissions do not allow
// publishing cmd_vel: Cyclone's access control refuses the topic (and so the writer).
TEST(SecureLink, AnAuthenticatedControllerWithoutPublishPermissionIsRefused) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureNoPublishPermission);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(secureRobot(), dir + "/robot213.txt");
  ASSERT_TRUE(gw::test::waitForOutput(robot, "idle: no command yet", 30)) << robot.output();
  ChildProcess viewer(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/viewer")),
                      dir + "/viewer213.txt");
  EXPECT_EQ(viewer.wait(60), 2) << viewer.output();
  EXPECT_NE(
      viewer.output().find("rt/robot1/cmd_vel': Not Allowed By Security (the enclave's signed permissions "
                           "do not allow it)"),
      std::string::npos)
      << viewer.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0);
  EXPECT_EQ(robot.output().find("moving"), std::string::npos) << robot.output();
}

TEST(SecureLink, AnExpiredCertificateIsRefusedWithAMessageNamingIt) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureExpired);
  const std::string dir = gw::test::tempDir();
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/expired")), dir + "/expired214.txt");
  EXPECT_EQ(robot.wait(30), 2) << robot.output();
  EXPECT_NE(robot.output().find("gw/expired/cert.pem: certificate refused: expired on "), std::string::npos)
      << robot.output();
  ChildProcess servo(concat({GW_CLI_PATH, "servo", kScene, "--robot", "dds"}, enclaveArgs("/gw/expired")),
                     dir + "/expired214-servo.txt");
  EXPECT_EQ(servo.wait(30), 2) << servo.output();
  EXPECT_NE(servo.output().find("certificate refused: expired on "), std::string::npos) << servo.output();
  // permissive: runs, unauthenticated, and says why
  ChildProcess permissive(concat(concat({GW_ROBOT_PATH, kScene, "--frames", "2"}, enclaveArgs("/gw/expired")),
                                 {"--security", "permissive"}),
                          dir + "/expired214-permissive.txt");
  EXPECT_EQ(permissive.wait(30), 0) << permissive.output();
  EXPECT_NE(permissive.output().find("UNAUTHENTICATED link (permissive: "), std::string::npos)
      << permissive.output();
}

// Also the control of the first test: the publications of an unauthenticated robot are
// discovered by the same means.
TEST(SecureLink, WithoutAKeystoreTheProgramsSayTheLinkIsUnauthenticated) {
  const int domain = gw::test::domain::kSecureNoKeystore;
  gw::test::useLoopbackDomain(domain);
  ChildProcess robot({GW_ROBOT_PATH, kScene}, gw::test::tempDir() + "/plain.txt");
  gw::dds::Participant p(domain);
  std::vector<std::string> seen;
  for (int i = 0; i < 300 && std::find(seen.begin(), seen.end(), "rt/robot1/pose") == seen.end(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    seen = othersPublications(p);
  }
  EXPECT_NE(std::find(seen.begin(), seen.end(), "rt/robot1/pose"), seen.end()) << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  EXPECT_NE(robot.output().find("UNAUTHENTICATED link (no keystore given)"), std::string::npos)
      << robot.output();
  // Without CYCLONEDDS_URI: the built-in loopback-only configuration.
  const std::string uri = std::getenv("CYCLONEDDS_URI");
  unsetenv("CYCLONEDDS_URI");
  ChildProcess builtin({GW_ROBOT_PATH, kScene, "--frames", "2"}, gw::test::tempDir() + "/builtin.txt");
  const int rc = builtin.wait(30);
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  EXPECT_EQ(rc, 0) << builtin.output();
  EXPECT_NE(builtin.output().find("loopback only (samples/cyclonedds-local.xml)"), std::string::npos)
      << builtin.output();
  EXPECT_NE(builtin.output().find("UNAUTHENTICATED link (no keystore given)"), std::string::npos)
      << builtin.output();
}

// In a copy of the test keystore: the robot's certificate and key replaced by those of
// another keystore's CA, then a missing file. grasp-robot refuses to start (enforce, the
// default), naming the file and the reason.
TEST(SecureLink, ACertificateOfAnotherCaAndAMissingFileAreRefusedNamingTheFile) {
  namespace fs = std::filesystem;
  gw::test::useLoopbackDomain(gw::test::domain::kSecureForeignCa);
  const std::string dir = gw::test::tempDir(), copy = dir + "/keystore", other = dir + "/other";
  fs::copy(gw::test::secureKeystore(), copy, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
  gw::sec::createKeystore(other);
  gw::sec::EnclaveSpec e;
  e.path = "/gw/robot";
  gw::sec::addEnclave(other, e);
  for (const char* f : {"cert.pem", "key.pem"})
    fs::copy_file(other + "/enclaves/gw/robot/" + f, copy + "/enclaves/gw/robot/" + f,
                  fs::copy_options::overwrite_existing);
  const std::vector<std::string> args = {GW_ROBOT_PATH, kScene, "--keystore", copy, "--enclave", "/gw/robot"};
  ChildProcess foreign(args, dir + "/foreign.txt");
  EXPECT_EQ(foreign.wait(30), 2) << foreign.output();
  EXPECT_NE(foreign.output().find(copy +
                                  "/enclaves/gw/robot/cert.pem: certificate refused: not signed by the "
                                  "identity CA " +
                                  copy + "/enclaves/gw/robot/identity_ca.cert.pem"),
            std::string::npos)
      << foreign.output();
  fs::remove(copy + "/enclaves/gw/robot/governance.p7s");
  ChildProcess missing(args, dir + "/missing.txt");
  EXPECT_EQ(missing.wait(30), 2) << missing.output();
  EXPECT_NE(missing.output().find(copy + "/enclaves/gw/robot/governance.p7s: missing"), std::string::npos)
      << missing.output();
}

TEST(SecureLink, AMissingEnclaveFileIsNamed) {
  gw::test::useLoopbackDomain(gw::test::domain::kSecureMissingEnclave);
  ChildProcess robot(concat({GW_ROBOT_PATH, kScene}, enclaveArgs("/gw/nobody")),
                     gw::test::tempDir() + "/nobody216.txt");
  EXPECT_EQ(robot.wait(30), 2) << robot.output();
  EXPECT_NE(robot.output().find("enclaves/gw/nobody: missing: no enclave /gw/nobody"), std::string::npos)
      << robot.output();
}

}  // namespace secure_link_test
