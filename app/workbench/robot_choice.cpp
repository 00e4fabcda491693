#include "robot_choice.hpp"

#include <QRegularExpression>

#include "common/error.hpp"

namespace gw::app {

nlohmann::json RobotChoice::toJson() const {
  return {{"kind", dds ? "dds" : "in-process"},
          {"namespace", ns.toStdString()},
          {"stale_s", stale_s},
          {"domain", domain}};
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
    static const QRegularExpression ros_name("^/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$");
    if (!ros_name.match(c.ns).hasMatch())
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

QString statusText(const RobotChoice& c, const RobotLinkInfo& i) {
  using S = RobotLinkInfo::State;
  if (!c.dds || i.state == S::InProcess) return QStringLiteral("Robot: in-process (simulated)");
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

}  // namespace gw::app
