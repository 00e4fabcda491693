// The workbench's Robot choice: the menu (disabled with the reason in a build without
// DDS), the settings dialog, the status bar text, and the session file round trip.
#include <gtest/gtest.h>
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <fstream>

#include "middleware/dds_domains.hpp"
#include "robot_menu.hpp"
#include "session_file.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

namespace {

RobotChoice ddsChoice(const QString& ns, double stale_s, int domain) {
  RobotChoice c;
  c.dds = true;
  c.ns = ns;
  c.stale_s = stale_s;
  c.domain = domain;
  return c;
}

}  // namespace

TEST(RobotChoice, MenuOffersDdsOnlyWhenTheBuildHasIt) {
  Workbench b;
  RobotMenu* m = b.window.actions()->robotMenu();
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->inProcessAction()->isChecked());
  EXPECT_EQ(m->ddsAction()->isEnabled(), ddsAvailable());
  if (!ddsAvailable()) {
    EXPECT_TRUE(m->ddsAction()->toolTip().contains("without Cyclone DDS"))
        << m->ddsAction()->toolTip().toStdString();
    m->ddsAction()->trigger();  // a disabled action does nothing
    EXPECT_FALSE(b.session.robotChoice().dds);
    EXPECT_FALSE(b.session.setRobotChoice(ddsChoice("/robot1", 0.5, -1)));
    ASSERT_FALSE(b.errors.isEmpty());
    EXPECT_TRUE(b.errors.back().contains("without Cyclone DDS")) << b.errors.back().toStdString();
    return;
  }
  m->ddsAction()->trigger();
  EXPECT_TRUE(b.session.robotChoice().dds);
  EXPECT_TRUE(m->ddsAction()->isChecked());
  EXPECT_FALSE(m->inProcessAction()->isChecked());
  EXPECT_TRUE(b.window.workbenchStatusBar()->robotText().startsWith("Robot: DDS /robot1"))
      << b.window.workbenchStatusBar()->robotText().toStdString();
  m->inProcessAction()->trigger();
  EXPECT_FALSE(b.session.robotChoice().dds);
  EXPECT_EQ(b.window.workbenchStatusBar()->robotText(), "Robot: in-process (simulated)");
}

TEST(RobotChoice, SettingsDialogEditsNamespaceStalenessAndDomain) {
  RobotSettingsDialog d(ddsChoice("/robot1", 0.5, -1));
  d.namespaceEdit()->setText(" /arm2 ");
  d.staleEdit()->setValue(1.25);
  d.domainEdit()->setValue(7);
  const RobotChoice c = d.choice();
  EXPECT_TRUE(c.dds);
  EXPECT_EQ(c.ns, "/arm2");
  EXPECT_DOUBLE_EQ(c.stale_s, 1.25);
  EXPECT_EQ(c.domain, 7);
  EXPECT_EQ(d.domainEdit()->minimum(), -1);  // -1 shows as ROS_DOMAIN_ID
  EXPECT_EQ(d.domainEdit()->specialValueText(), "ROS_DOMAIN_ID");
}

TEST(RobotChoice, BadNamespaceOrStalenessIsRefusedAndTheChoiceKept) {
  Workbench b;
  EXPECT_FALSE(b.session.setRobotChoice(ddsChoice("/robot 1", 0.5, -1)));
  EXPECT_FALSE(b.session.setRobotChoice(ddsChoice("/robot1", 0.0, -1)));
  EXPECT_FALSE(b.session.setRobotChoice(ddsChoice("/robot1", 0.5, 300)));
  EXPECT_FALSE(b.session.robotChoice().dds);
  EXPECT_EQ(b.errors.size(), 3);
}

TEST(RobotChoice, StatusTextSaysConnectedWaitingOrStale) {
  const RobotChoice c = ddsChoice("/robot1", 0.5, -1);
  RobotLinkInfo i;
  i.state = RobotLinkInfo::State::Connected;
  i.state_age_s = 0.012;
  EXPECT_EQ(statusText(c, i), "Robot: DDS /robot1 — connected (state 12 ms old)");
  i.state = RobotLinkInfo::State::Waiting;
  EXPECT_EQ(statusText(c, i), "Robot: DDS /robot1 — waiting for grasp-robot");
  i.state = RobotLinkInfo::State::Stale;
  i.state_age_s = 0.6;
  EXPECT_EQ(statusText(c, i), "Robot: DDS /robot1 — stale: no state for 600 ms — robot stopped");
  i.state_age_s = 2.04;
  EXPECT_EQ(statusText(c, i), "Robot: DDS /robot1 — stale: no state for 2.0 s — robot stopped");
  EXPECT_TRUE(i.stopped());
  EXPECT_EQ(statusText(RobotChoice{}, i), "Robot: in-process (simulated)");
}

TEST(RobotChoice, SessionFileRoundTrip) {
  const std::string dir = gw::test::tempDir();
  const QString path = QString::fromStdString(dir + "/robot.gwsession");
  const RobotChoice want =
      ddsAvailable() ? ddsChoice("/cell_3/arm", 0.8, gw::test::domain::kWorkbenchSessionFile) : RobotChoice{};
  {
    Workbench b;
    b.open(gw::test::sceneDefault());
    RobotChoice in_process;
    in_process.ns = "/cell_3/arm";  // the settings are kept while in-process
    in_process.stale_s = 0.8;
    in_process.domain = gw::test::domain::kWorkbenchSessionFile;
    ASSERT_TRUE(b.session.setRobotChoice(ddsAvailable() ? want : in_process));
    ASSERT_TRUE(b.session.engine()->waitIdle(30000));
    ASSERT_TRUE(b.window.actions()->saveSession(path));
  }
  Workbench b2;
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  ASSERT_TRUE(b2.session.engine()->waitIdle(30000));
  EXPECT_EQ(b2.session.robotChoice().dds, want.dds);
  EXPECT_EQ(b2.session.robotChoice().ns, "/cell_3/arm");
  EXPECT_DOUBLE_EQ(b2.session.robotChoice().stale_s, 0.8);
  EXPECT_EQ(b2.session.robotChoice().domain, gw::test::domain::kWorkbenchSessionFile);
  EXPECT_EQ(b2.window.actions()->robotMenu()->ddsAction()->isChecked(), want.dds);
  if (want.dds)  // nothing runs on its domain: the scene waits for its robot
    EXPECT_EQ(b2.session.robotStatus().state, RobotLinkInfo::State::Waiting)
        << b2.window.workbenchStatusBar()->robotText().toStdString();
}

TEST(RobotChoice, SessionWithABadRobotIsRefusedWholesale) {
  const std::string dir = gw::test::tempDir();
  for (const char* robot : {R"({"kind": "ethernet"})", R"({"kind": "dds", "stale_s": -1})",
                            R"({"kind": "dds", "namespace": "robot 1"})", R"("dds")"}) {
    SCOPED_TRACE(robot);
    const std::string p = dir + "/bad_robot.gwsession";
    std::ofstream(p) << R"({"format": "grasp-workbench-session", "version": 1, "robot": )" << robot << "}";
    Workbench b;
    EXPECT_FALSE(b.window.actions()->loadSession(QString::fromStdString(p)));
    ASSERT_FALSE(b.errors.isEmpty());
    EXPECT_TRUE(b.errors.back().contains("robot")) << b.errors.back().toStdString();
    EXPECT_FALSE(b.session.robotChoice().dds);
  }
}

TEST(RobotChoice, SecurityRoundTripsThroughJsonAndBadSecurityIsNamed) {
  RobotChoice c = ddsChoice("/robot1", 0.5, -1);
  EXPECT_FALSE(c.toJson().contains("security"));  // no keystore: ROS_SECURITY_* variables
  c.keystore = "/srv/lab keystore";
  c.enclave = "/grasp_workbench/controller";
  c.permissive = true;
  const nlohmann::json j = c.toJson();
  EXPECT_EQ(j["security"]["mode"], "permissive");
  EXPECT_EQ(RobotChoice::fromJson(j), c);
  const std::vector<std::pair<const char*, const char*>> bad = {
      {R"({"keystore": "/k"})", "robot.security.enclave"},
      {R"({"keystore": "/k", "enclave": "controller"})", "is not an enclave path"},
      {R"({"keystore": "/k", "enclave": "/gw/c", "mode": "strict"})", "robot.security.mode"},
      {R"({"keystore": 3, "enclave": "/gw/c"})", "robot.security.keystore\" must be a string"},
      {R"({"enclave": "/gw/c"})", "must name the keystore folder"},
      {R"("on")", "robot.security\" must be an object"}};
  for (const auto& [security, why] : bad) {
    SCOPED_TRACE(security);
    nlohmann::json b = ddsChoice("/robot1", 0.5, -1).toJson();
    b["security"] = nlohmann::json::parse(security);
    try {
      RobotChoice::fromJson(b);
      ADD_FAILURE() << "accepted";
    } catch (const gw::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

TEST(RobotChoice, SettingsDialogEditsTheSecurityAndChecksTheCredentials) {
  RobotSettingsDialog d(ddsChoice("/robot1", 0.5, -1));
  const std::string dir = gw::test::tempDir() + "/no-keystore-here";
  d.keystoreEdit()->setText(QString::fromStdString(" " + dir + " "));
  d.enclaveEdit()->setText("/grasp_workbench/controller");
  const RobotChoice c = d.choice();
  EXPECT_EQ(c.keystore.toStdString(), dir);
  EXPECT_EQ(c.enclave, "/grasp_workbench/controller");
  EXPECT_FALSE(c.permissive);
  const QString check = d.securityCheck()->text();
  d.adjustSize();
  EXPECT_TRUE(
      d.grab().save(QString::fromStdString(gw::test::tempDir() + "/robot_settings.png")));  // to look at
  if (ddsAvailable()) {  // enforce: the first missing file is named
    EXPECT_TRUE(check.contains("missing") && check.contains("no-keystore-here")) << check.toStdString();
    d.securityModeEdit()->setCurrentIndex(1);
    EXPECT_TRUE(d.choice().permissive);
    EXPECT_TRUE(d.securityCheck()->text().startsWith("UNAUTHENTICATED link (permissive"))
        << d.securityCheck()->text().toStdString();
  } else {
    EXPECT_TRUE(check.contains("without Cyclone DDS")) << check.toStdString();
  }
}

TEST(RobotChoice, StatusTextEndsWithTheLinksSecurity) {
  RobotLinkInfo i;
  i.state = RobotLinkInfo::State::Connected;
  i.state_age_s = 0.012;
  i.security = "secured as CN=/gw/controller";
  EXPECT_EQ(statusText(ddsChoice("/robot1", 0.5, -1), i),
            "Robot: DDS /robot1 — connected (state 12 ms old) · secured as CN=/gw/controller");
}
