// grasp-robot: the simulated robot (and its stereo head) of a scene as extended
// components on DDS (thesis fig. 3.4), wire-compatible with ROS 2. See
// core/middleware/robot_server.hpp for the cycle and robot_topics.hpp for the topics.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/install_layout.hpp"
#include "middleware/dds_security.hpp"
#include "middleware/robot_server.hpp"
#include "middleware/robot_topics.hpp"

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

const char* kUsage =
    "usage: grasp-robot SCENE.json [--ns /robot1] [--no-camera] [--lockstep] [--watchdog SECONDS]\n"
    "                   [--frames N] [--domain ID] [--wait-peer SECONDS]\n"
    "                   [--lockstep-wait SECONDS]\n"
    "                   [--keystore DIR --enclave PATH [--security enforce|permissive]]\n"
    "       grasp-robot --help | --version\n"
    "  Subscribes <ns>/cmd_vel (geometry_msgs/TwistStamped), publishes <ns>/pose, <ns>/status and\n"
    "  <ns>/left/image_raw, <ns>/right/image_raw. Domain: --domain, else ROS_DOMAIN_ID, else 0.\n"
    "  Loopback only (samples/cyclonedds-local.xml) unless CYCLONEDDS_URI is set.\n"
    "  DDS Security (docs/security.md): --keystore/--enclave, else ROS_SECURITY_* when\n"
    "  ROS_SECURITY_ENABLE=true; without, the link is unauthenticated. enforce (default):\n"
    "  refuse to start without valid credentials; permissive: run unauthenticated then.\n";

double number(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end) throw UsageError(opt + " expects a number, got '" + v + "'");
  return d;
}

struct Args {
  std::string scene;
  bool help = false, version = false;
  gw::dds::RobotServerOptions opt;
  int domain = -1;
  gw::dds::SecurityOptions security = gw::dds::securityFromEnvironment();
};

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> v(argv + 1, argv + argc);
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= v.size()) throw UsageError(v[i] + " needs a value");
      return v[++i];
    };
    if (v[i] == "--help" || v[i] == "-h")
      a.help = true;
    else if (v[i] == "--version")
      a.version = true;
    else if (v[i] == "--ns")
      a.opt.ns = value();
    else if (v[i] == "--no-camera")
      a.opt.camera = false;
    else if (v[i] == "--lockstep")
      a.opt.lockstep = true;
    else if (v[i] == "--watchdog")
      a.opt.watchdog_s = number("--watchdog", value());
    else if (v[i] == "--frames")
      a.opt.max_frames = static_cast<long>(number("--frames", value()));
    else if (v[i] == "--domain")
      a.domain = static_cast<int>(number("--domain", value()));
    else if (v[i] == "--lockstep-wait")
      a.opt.lockstep_wait_s = number("--lockstep-wait", value());
    else if (v[i] == "--wait-peer")
      a.opt.wait_for_peer_s = number("--wait-peer", value());
    else if (v[i] == "--keystore")
      a.security.keystore = value();
    else if (v[i] == "--enclave")
      a.security.enclave = value();
    else if (v[i] == "--security")
      a.security.mode = gw::dds::parseSecurityMode(value());
    else if (v[i].rfind("--", 0) == 0)
      throw UsageError("unknown option " + v[i]);
    else if (a.scene.empty())
      a.scene = v[i];
    else
      throw UsageError("expected one scene file, got also '" + v[i] + "'");
  }
  if (a.help || a.version) return a;
  if (a.scene.empty()) throw UsageError("expected a scene file");
  if (!(a.opt.watchdog_s > 0)) throw UsageError("--watchdog must be > 0 s");
  if (!(a.opt.lockstep_wait_s > 0)) throw UsageError("--lockstep-wait must be > 0 s");
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    if (a.help || a.version) {
      std::cout << (a.help ? std::string(kUsage) : std::string("grasp-robot ") + gw::versionString() + "\n");
      return 0;
    }
    const std::string config = gw::dds::useLocalConfigUnlessSet();
    const int domain = a.domain >= 0 ? a.domain : gw::dds::rosDomainId();
    const gw::dds::RobotTopics t = gw::dds::RobotTopics::forNamespace(a.opt.ns);
    gw::Scene scene = gw::loadScene(a.scene);
    const gw::dds::LinkSecurity security =
        gw::dds::LinkSecurity::prepare(a.security);  // enforce: names the file
    gw::dds::Participant participant(domain, security);
    gw::dds::RobotServer server(participant, std::move(scene), a.opt);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::cout << "grasp-robot: scene " << a.scene << ", DDS domain " << domain << ", " << config << "\n"
              << "  subscribes " << t.cmd_vel << "; publishes " << t.pose << ", " << t.status
              << (a.opt.camera ? ", " + t.left_image + ", " + t.right_image : std::string()) << "\n"
              << "  " << (a.opt.lockstep ? "lockstep" : "real time") << ", watchdog " << a.opt.watchdog_s
              << " s, one controller at a time\n"
              << "  " << security.description() << std::endl;
    const long n = server.run(g_stop, std::cout);
    std::cout << "grasp-robot: stopped after " << n << " frames" << std::endl;
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "grasp-robot: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "grasp-robot: " << e.what() << "\n";
    return 2;
  }
}
