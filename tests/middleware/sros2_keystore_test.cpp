// A keystore as SROS2 writes it (ros2 security create_keystore / create_enclave), made here
// without the project's code: the openssl tool for the CA, the node key and certificate and
// the S/MIME signatures, and the XML text SROS2 generates -- governance for the one domain
// of ROS_DOMAIN_ID, a node enclave with SROS2's default wildcard permissions (its default
// policy through its permissions.xsl: rt/*, rq/*Request, rr/*Reply, the action topics, and
// ros_discovery_info in a second allow rule), validity in Python's isoformat with "+00:00",
// no XML declaration, and identity_ca / permissions_ca / governance as relative symlinks.
// Then, in that keystore: grasp-cli keystore add-enclave writes the robot's enclave (with
// --publish / --subscribe), grasp-robot runs with it, and grasp-cli servo with the SROS2
// node's enclave commands it -- the two directions of "one keystore, both tools".
// Needs the openssl tool (cmake/scripts/setup-deps.sh installs it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "secure_keystore.hpp"

namespace sros2_keystore_test {

namespace fs = std::filesystem;
using gw::test::ChildProcess;

const std::string kScene = gw::test::sourceDir() + "/samples/scenes/default.json";
const int kDomain = gw::test::domain::kSros2Enclave;

/// Runs `cmd` with /bin/sh in `dir`; "" when it exits 0, else the command and its output.
std::string shell(const std::string& dir, const std::string& cmd, const std::string& log) {
  ChildProcess p({"/bin/sh", "-c", "cd '" + dir + "' && " + cmd}, log);
  const int rc = p.wait(60);
  return rc == 0 ? "" : "$ " + cmd + "\nexit " + std::to_string(rc) + ": " + p.output();
}

std::string governanceXml(int domain) {  // SROS2's policy/defaults/dds/governance.xml
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_governance.xsd\">\n"
         "  <domain_access_rules>\n    <domain_rule>\n"
         "      <domains>\n        <id>" +
         std::to_string(domain) +
         "</id>\n      </domains>\n"
         "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
         "      <enable_join_access_control>true</enable_join_access_control>\n"
         "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
         "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
         "      <rtps_protection_kind>SIGN</rtps_protection_kind>\n"
         "      <topic_access_rules>\n        <topic_rule>\n"
         "          <topic_expression>*</topic_expression>\n"
         "          <enable_discovery_protection>true</enable_discovery_protection>\n"
         "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
         "          <enable_read_access_control>true</enable_read_access_control>\n"
         "          <enable_write_access_control>true</enable_write_access_control>\n"
         "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
         "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
         "        </topic_rule>\n      </topic_access_rules>\n"
         "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
}

std::string topics(const char* element) {
  std::string s = std::string("        <") + element + ">\n          <topics>\n";
  for (const char* t :
       {"rq/*/_action/cancel_goalRequest", "rq/*/_action/get_resultRequest", "rq/*/_action/send_goalRequest",
        "rq/*Request", "rr/*/_action/cancel_goalReply", "rr/*/_action/get_resultReply",
        "rr/*/_action/send_goalReply", "rr/*Reply", "rt/*/_action/feedback", "rt/*/_action/status", "rt/*"})
    s += std::string("            <topic>") + t + "</topic>\n";
  return s + "          </topics>\n        </" + element + ">\n";
}

/// SROS2's default permissions of enclave `name`, valid [from, to] (isoformat, "+00:00").
std::string permissionsXml(const std::string& name, int domain, const std::string& from,
                           const std::string& to) {
  const std::string domains =
      "        <domains>\n          <id>" + std::to_string(domain) + "</id>\n        </domains>\n";
  return "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
         "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/"
         "omg_shared_ca_permissions.xsd\">\n"
         "  <permissions>\n    <grant name=\"" +
         name + "\">\n      <subject_name>CN=" + name +
         "</subject_name>\n      <validity>\n        <not_before>" + from +
         "</not_before>\n        <not_after>" + to + "</not_after>\n      </validity>\n      <allow_rule>\n" +
         domains + topics("publish") + topics("subscribe") + "      </allow_rule>\n      <allow_rule>\n" +
         domains +
         "        <publish>\n          <topics>\n            <topic>ros_discovery_info</topic>\n"
         "          </topics>\n        </publish>\n        <subscribe>\n          <topics>\n"
         "            <topic>ros_discovery_info</topic>\n          </topics>\n        </subscribe>\n"
         "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
}

const char* kOpensslCnf =
    "[req]\ndistinguished_name = dn\nx509_extensions = ca_ext\n[dn]\n"
    "[ca_ext]\nbasicConstraints = critical, CA:TRUE, pathlen:1\n"
    "[node_ext]\nbasicConstraints = CA:FALSE\n";

/// `ros2 security create_keystore DIR` with ROS_DOMAIN_ID = domain, by the openssl tool.
void createSros2Keystore(const std::string& ks, int domain, const std::string& log) {
  fs::remove_all(ks);
  for (const char* d : {"public", "private", "enclaves"}) fs::create_directories(fs::path(ks) / d);
  std::ofstream(fs::path(ks) / "openssl.cnf") << kOpensslCnf;
  std::ofstream(fs::path(ks) / "enclaves/governance.xml") << governanceXml(domain);
  const std::string o = GW_OPENSSL_TOOL;
  for (const std::string& cmd :
       {o + " genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out private/ca.key.pem",
        o + " req -config openssl.cnf -x509 -new -key private/ca.key.pem -subj /CN=sros2CA -days 3650 -sha256"
            " -out public/ca.cert.pem",
        std::string("ln -s ca.cert.pem public/identity_ca.cert.pem && ln -s ca.cert.pem "
                    "public/permissions_ca.cert.pem && ln -s ca.key.pem private/identity_ca.key.pem && "
                    "ln -s ca.key.pem private/permissions_ca.key.pem"),
        o + " smime -sign -text -in enclaves/governance.xml -out enclaves/governance.p7s"
            " -signer public/permissions_ca.cert.pem -inkey private/permissions_ca.key.pem"})
    ASSERT_EQ(shell(ks, cmd, log), "");
}

/// `ros2 security create_enclave DIR name` (name "/a/b", two levels), by the openssl tool.
void createSros2Enclave(const std::string& ks, const std::string& name, int domain, const std::string& log) {
  const fs::path dir = fs::path(ks) / "enclaves" / name.substr(1);
  fs::create_directories(dir);
  const std::string o = GW_OPENSSL_TOOL, cnf = "../../../openssl.cnf";
  std::string escaped;  // -subj separates with '/': a '/' inside the CN is escaped
  for (const char c : name) escaped += c == '/' ? std::string("\\/") : std::string(1, c);
  for (const std::string& cmd :
       {std::string("ln -s ../../../public/identity_ca.cert.pem identity_ca.cert.pem && ln -s "
                    "../../../public/permissions_ca.cert.pem permissions_ca.cert.pem && ln -s "
                    "../../governance.p7s governance.p7s"),
        o + " genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out key.pem",
        o + " req -config " + cnf + " -new -key key.pem -subj '/CN=" + escaped + "' -out node.csr",
        o +
            " x509 -req -in node.csr -CA identity_ca.cert.pem -CAkey ../../../private/identity_ca.key.pem"
            " -set_serial 7 -days 3650 -sha256 -extfile " +
            cnf + " -extensions node_ext -out cert.pem",
        // The validity of the permissions: the certificate's, in Python's isoformat.
        o + " x509 -in cert.pem -noout -startdate -enddate > dates.txt"})
    ASSERT_EQ(shell(dir.string(), cmd, log), "");
  std::ifstream dates(dir / "dates.txt");
  std::string from, to;
  std::getline(dates, from);
  std::getline(dates, to);
  const auto iso = [&](const std::string& line) {  // "notBefore=Dec 25 08:50:00 2026 GMT"
    const std::string f = line.substr(line.find('=') + 1);
    ChildProcess p({"/usr/bin/date", "-u", "-d", f, "+%Y-%m-%dT%H:%M:%S+00:00"}, log + ".date");
    EXPECT_EQ(p.wait(10), 0);
    std::string out = p.output();
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  };
  std::ofstream(dir / "permissions.xml") << permissionsXml(name, domain, iso(from), iso(to));
  const std::string sign = o +
                           " smime -sign -text -in permissions.xml -out permissions.p7s -signer "
                           "permissions_ca.cert.pem -inkey ../../../private/permissions_ca.key.pem";
  ASSERT_EQ(shell(dir.string(), sign, log), "");
}

TEST(Sros2Keystore, ANodeEnclaveOfSros2sFormDrivesTheRobotWhoseEnclaveGraspCliAddedToThatKeystore) {
  ASSERT_TRUE(std::string(GW_OPENSSL_TOOL).size() > 0 && fs::exists(GW_OPENSSL_TOOL))
      << "the openssl tool is missing (cmake/scripts/setup-deps.sh installs it)";
  gw::test::useLoopbackDomain(kDomain);
  const std::string dir = gw::test::tempDir(), ks = dir + "/sros2-keystore", log = dir + "/openssl.txt";
  ASSERT_NO_FATAL_FAILURE(createSros2Keystore(ks, kDomain, log));
  ASSERT_NO_FATAL_FAILURE(createSros2Enclave(ks, "/sros2/teleop", kDomain, log));
  ASSERT_TRUE(fs::is_symlink(fs::path(ks) / "enclaves/sros2/teleop/governance.p7s"));

  ChildProcess add(
      {GW_CLI_PATH, "keystore", "add-enclave", ks, "/gw/robot", "--publish", "/robot1/pose", "/robot1/status",
       "/robot1/left/image_raw", "/robot1/right/image_raw", "--subscribe", "/robot1/cmd_vel"},
      dir + "/add.txt");
  ASSERT_EQ(add.wait(60), 0) << add.output();
  EXPECT_NE(add.output().find("checked: CN=/gw/robot"), std::string::npos) << add.output();
  std::ifstream perm(fs::path(ks) / "enclaves/gw/robot/permissions.xml");
  const std::string perm_text((std::istreambuf_iterator<char>(perm)), std::istreambuf_iterator<char>());
  EXPECT_NE(perm_text.find("<topic>rt/robot1/cmd_vel</topic>"), std::string::npos) << perm_text;
  EXPECT_NE(perm_text.find("<topic>rt/robot1/left/image_raw</topic>"), std::string::npos) << perm_text;

  ChildProcess robot({GW_ROBOT_PATH, kScene, "--keystore", ks, "--enclave", "/gw/robot"}, dir + "/robot.txt");
  ChildProcess teleop({GW_CLI_PATH, "servo", kScene, "--robot", "dds", "--frames", "40", "--keystore", ks,
                       "--enclave", "/sros2/teleop"},
                      dir + "/teleop.txt");
  EXPECT_EQ(teleop.wait(120), 0) << teleop.output() << "\n--- robot:\n" << robot.output();
  EXPECT_NE(teleop.output().find("DDS Security: enclave /sros2/teleop (CN=/sros2/teleop"), std::string::npos)
      << teleop.output();
  EXPECT_TRUE(gw::test::waitForOutput(robot, "(commanded by CN=/sros2/teleop)", 10)) << robot.output();
  robot.signal(SIGTERM);
  EXPECT_EQ(robot.wait(10), 0) << robot.output();
  EXPECT_NE(robot.output().find("DDS Security: enclave /gw/robot (CN=/gw/robot"), std::string::npos)
      << robot.output();
}

}  // namespace sros2_keystore_test
