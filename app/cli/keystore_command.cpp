// grasp-cli keystore: a DDS Security keystore in SROS2's layout (core/security/keystore.hpp)
//   grasp-cli keystore create DIR
//   grasp-cli keystore add-enclave DIR /grasp_workbench/controller [--role controller]
//             [--ns /robot1] [--publish TOPIC...] [--subscribe TOPIC...] [--days N]
// --role gives the topics of robot_topics.hpp: robot (subscribes cmd_vel, publishes the
// pose, status and images), controller (the reverse), viewer (subscribes all but cmd_vel).
#include <CLI/CLI.hpp>
#include <iostream>

#include "command.hpp"
#include "common/error.hpp"
#include "security/credentials.hpp"
#include "security/keystore.hpp"
#ifdef GW_HAVE_DDS
#include "middleware/robot_topics.hpp"
#endif

namespace gw::cli {
namespace {

struct KeystoreOptions {
  std::string dir, enclave, role, ns = "/robot1";
  std::vector<std::string> publish, subscribe;
  double days = 365;
  CLI::App *create = nullptr, *add = nullptr;
};

void addRoleTopics(const KeystoreOptions& o, sec::EnclaveSpec& e) {
  if (o.role.empty()) return;
#ifdef GW_HAVE_DDS
  const dds::RobotTopics t = dds::RobotTopics::forNamespace(o.ns);
  const std::vector<std::string> state{t.pose, t.status, t.left_image, t.right_image};
  auto add = [](std::vector<std::string>& to, const std::vector<std::string>& v) {
    to.insert(to.end(), v.begin(), v.end());
  };
  if (o.role == "robot") {
    add(e.publish, state);
    e.subscribe.push_back(t.cmd_vel);
  } else if (o.role == "controller") {
    e.publish.push_back(t.cmd_vel);
    add(e.subscribe, state);
  } else if (o.role == "viewer") {
    add(e.subscribe, state);
  } else {
    throw UsageError("--role must be robot, controller or viewer");
  }
#else
  (void)e;
  throw UsageError("--role: this grasp-cli was built without Cyclone DDS; give --publish/--subscribe");
#endif
}

int runKeystore(const KeystoreOptions& o) {
  if (o.create->parsed()) {
    sec::createKeystore(o.dir);
    std::cout << "keystore created: " << o.dir << " (CA public/ca.cert.pem, key private/ca.key.pem 0600, "
              << "signed governance enclaves/governance.p7s)\n";
    return 0;
  }
  sec::EnclaveSpec e;
  e.path = o.enclave;
  e.publish = o.publish;
  e.subscribe = o.subscribe;
  e.valid_days = o.days;
  addRoleTopics(o, e);
  sec::addEnclave(o.dir, e);
  const sec::EnclaveFiles f = sec::enclaveFiles(o.dir, o.enclave);
  std::cout << "enclave " << o.enclave << ": " << f.dir << "\n  publish:";
  for (const auto& t : e.publish) std::cout << " " << t;
  std::cout << "\n  subscribe:";
  for (const auto& t : e.subscribe) std::cout << " " << t;
  std::cout << "\n  valid " << o.days << " days\n";
  try {
    const sec::CheckedEnclave c = sec::checkEnclave(o.dir, o.enclave);
    std::cout << "  checked: " << c.subject << ", valid until " << c.not_after << " UTC\n";
  } catch (const InputError& err) {
    std::cout << "  not usable: " << err.what() << "\n";  // e.g. --days 0: expired at once
  }
  return 0;
}

Runner defineKeystore(CLI::App& app) {
  auto o = std::make_shared<KeystoreOptions>();
  app.require_subcommand(1, 1);
  o->create = app.add_subcommand("create", "create a keystore: CA, its key, signed governance");
  o->create->add_option("DIR", o->dir, "keystore folder (created)")->required();
  o->add = app.add_subcommand("add-enclave", "issue an enclave: key, certificate, signed permissions");
  o->add->add_option("DIR", o->dir, "keystore folder")->required();
  o->add->add_option("ENCLAVE", o->enclave, "enclave path, e.g. /grasp_workbench/controller")->required();
  o->add->add_option("--publish", o->publish, "topics it may publish (/robot1/cmd_vel or rt/robot1/cmd_vel)");
  o->add->add_option("--subscribe", o->subscribe, "topics it may subscribe to");
  o->add->add_option("--role", o->role, "robot, controller or viewer: the robot's topics (under --ns)");
  o->add->add_option("--ns", o->ns, "ROS namespace of the robot's topics for --role (default /robot1)");
  o->add->add_option("--days", o->days,
                     "validity of the certificate and permissions (default 365; 0: expired)");
  return [o] { return runKeystore(*o); };
}

const Registration keystoreCommand{"keystore", "DDS Security keystore (SROS2 layout): create, add-enclave",
                                   &defineKeystore};

}  // namespace
}  // namespace gw::cli
