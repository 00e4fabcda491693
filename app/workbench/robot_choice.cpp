#include "robot_choice.hpp"

#include <QRegularExpression>

#include "common/error.hpp"

namespace gw::app {

namespace {

const QRegularExpression& rosName() {
  static const QRegularExpression re("^/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$");
  return re;
}

std::string stringField(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_string()) throw InputError("session", "\"" + where + "\" must be a string");
  return v.get<std::string>();
}

/// The "security" object of a robot choice (a keystore, its enclave, the mode).
void readSecurity(const nlohmann::json& j, RobotChoice& c) {
  if (!j.is_object()) throw InputError("session", "\"robot.security\" must be an object");
  if (j.contains("keystore"))
    c.keystore = QString::fromStdString(stringField(j, "keystore", "robot.security.keystore"));
  if (j.contains("enclave"))
    c.enclave = QString::fromStdString(stringField(j, "enclave", "robot.security.enclave"));
  if (j.contains("mode")) {
    const std::string mode = stringField(j, "mode", "robot.security.mode");
    if (mode != "enforce" && mode != "permissive")
      throw InputError("session",
                       "\"robot.security.mode\" must be \"enforce\" or \"permissive\", not \"" + mode + "\"");
    c.permissive = mode == "permissive";
  }
  if (c.keystore.isEmpty())
    throw InputError("session", "\"robot.security.keystore\" must name the keystore folder");
  if (!c.enclave.startsWith('/') || !rosName().match(c.enclave).hasMatch())
    throw InputError("session", "\"robot.security.enclave\" \"" + c.enclave.toStdString() +
                                    "\" is not an enclave path (e.g. /grasp_workbench/controller)");
}

}  // namespace

nlohmann::json RobotChoice::toJson() const {
  nlohmann::json j = {{"kind", dds ? "dds" : "in-process"},
                      {"namespace", ns.toStdString()},
                      {"stale_s", stale_s},
                      {"domain", domain}};
  if (!keystore.isEmpty())
    j["security"] = {{"keystore", keystore.toStdString()},
                     {"enclave", enclave.toStdString()},
                     {"mode", permissive ? "permissive" : "enforce"}};
  return j;
}

RobotChoice RobotChoice::fromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw InputError("session", "\"robot\" must be an object");
  RobotChoice c;
  const std::string kind = j.value("kind", std::string("in-process"));
  if (kind != "dds" && kind != "in-process")
    throw InputError("session", "\"robot.kind\" must be \"in-process\" or \"dds\", not \"" + kind + "\"");
  c.dds = kind == "dds";
  if (j.contains("namespace")) {
    if (!j["namespace"].is_string()) throw InputError("session", "\"robot.namespace\" must be a string");
    c.ns = QString::fromStdString(j["namespace"].get<std::string>());
    if (!rosName().match(c.ns).hasMatch())
      throw InputError("session", "\"robot.namespace\" \"" + c.ns.toStdString() +
                                      "\" is not a ROS name (e.g. /robot1: letters, digits, _ and /)");
  }
  if (j.contains("stale_s")) {
    if (!j["stale_s"].is_number()) throw InputError("session", "\"robot.stale_s\" must be a number");
    c.stale_s = j["stale_s"].get<double>();
    if (!(c.stale_s >= 0.01 && c.stale_s <= 60))
      throw InputError("session",
                       "\"robot.stale_s\" must be in 0.01..60 s, got " + std::to_string(c.stale_s));
  }
  if (j.contains("domain")) {
    if (!j["domain"].is_number_integer()) throw InputError("session", "\"robot.domain\" must be an integer");
    c.domain = j["domain"].get<int>();
    if (c.domain < -1 || c.domain > 232)
      throw InputError("session", "\"robot.domain\" must be -1 (ROS_DOMAIN_ID) or 0..232, got " +
                                      std::to_string(c.domain));
  }
  if (j.contains("security")) readSecurity(j["security"], c);
  return c;
}

bool ddsAvailable() {
#ifdef GW_HAVE_DDS
  return true;
#else
  return false;
#endif
}

QString ddsUnavailableReason() {
  return ddsAvailable() ? QString()
                        : QStringLiteral(
                              "this workbench was built without Cyclone DDS (install cyclonedds-dev "
                              "and rebuild to connect to grasp-robot or a ROS 2 robot)");
}

namespace {
QString ageText(double age_s) {
  return age_s < 1 ? QStringLiteral("%1 ms").arg(qRound(age_s * 1000))
                   : QStringLiteral("%1 s").arg(age_s, 0, 'f', 1);
}
}  // namespace

namespace {

QString linkText(const RobotChoice& c, const RobotLinkInfo& i) {
  using S = RobotLinkInfo::State;
  const QString head = QStringLiteral("Robot: DDS %1 — ").arg(c.ns);
  switch (i.state) {
    case S::InProcess:
    case S::NotUsed:
      return head + QStringLiteral("not used (open the scene grasp-robot runs)");
    case S::Waiting:
      return head + QStringLiteral("waiting for grasp-robot");
    case S::Connected:
      return head + (i.state_age_s >= 0
                         ? QStringLiteral("connected (state %1 old)").arg(ageText(i.state_age_s))
                         : QStringLiteral("connected (images, no state yet)"));
    case S::Stale:
      return head +
             (i.state_age_s >= 0 ? QStringLiteral("stale: no state for %1").arg(ageText(i.state_age_s))
                                 : QStringLiteral("stale")) +
             QStringLiteral(" — robot stopped");
    case S::NoRobot:
      return head + QStringLiteral("no robot answered — stopped");
    case S::Failed:
      return head + QStringLiteral("failed: %1").arg(i.reason);
  }
  return head;
}

}  // namespace

QString statusText(const RobotChoice& c, const RobotLinkInfo& i) {
  if (!c.dds || i.state == RobotLinkInfo::State::InProcess)
    return QStringLiteral("Robot: in-process (simulated)");
  const QString text = linkText(c, i);
  return i.security.isEmpty() ? text : text + QStringLiteral(" · ") + i.security;
}

}  // namespace gw::app
