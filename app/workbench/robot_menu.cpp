#include "robot_menu.hpp"

#include <QActionGroup>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSpinBox>
#include <QToolButton>

#include "robot_host.hpp"

namespace gw::app {

RobotSettingsDialog::RobotSettingsDialog(const RobotChoice& choice, QWidget* parent)
    : QDialog(parent), base_(choice) {
  setWindowTitle(tr("Robot over DDS"));
  auto* form = new QFormLayout(this);
  ns_ = new QLineEdit(choice.ns, this);
  ns_->setToolTip(
      tr("ROS namespace of the robot's topics: <ns>/cmd_vel, <ns>/pose, <ns>/status, "
         "<ns>/left/image_raw, <ns>/right/image_raw"));
  stale_ = new QDoubleSpinBox(this);
  stale_->setRange(0.01, 60);
  stale_->setDecimals(2);
  stale_->setSingleStep(0.1);
  stale_->setSuffix(tr(" s"));
  stale_->setValue(choice.stale_s);
  stale_->setToolTip(tr("The controller stops (zero velocity) when the robot's pose is older than this"));
  domain_ = new QSpinBox(this);
  domain_->setRange(-1, 232);
  domain_->setSpecialValueText(tr("ROS_DOMAIN_ID"));
  domain_->setValue(choice.domain);
  form->addRow(tr("Namespace:"), ns_);
  form->addRow(tr("Stale after:"), stale_);
  form->addRow(tr("DDS domain:"), domain_);
  addSecurityRows(form);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

void RobotSettingsDialog::addSecurityRows(QFormLayout* form) {
  keystore_ = new QLineEdit(base_.keystore, this);
  keystore_->setObjectName("robotKeystore");
  keystore_->setPlaceholderText(tr("none: ROS_SECURITY_* variables, else unauthenticated"));
  keystore_->setToolTip(
      tr("Keystore folder in SROS2's layout (grasp-cli keystore create DIR; docs/security.md): "
         "the link is authenticated, its commands signed and encrypted with DDS Security"));
  auto* browse = new QToolButton(this);
  browse->setText(tr("..."));
  browse->setToolTip(tr("Choose the keystore folder"));
  connect(browse, &QToolButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("DDS Security keystore"), keystore_->text());
    if (!dir.isEmpty()) keystore_->setText(dir);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(keystore_, 1);
  row->addWidget(browse);
  enclave_ = new QLineEdit(base_.enclave, this);
  enclave_->setObjectName("robotEnclave");
  enclave_->setPlaceholderText("/grasp_workbench/controller");
  enclave_->setToolTip(
      tr("The workbench's enclave in the keystore (grasp-cli keystore add-enclave DIR "
         "/grasp_workbench/controller --role controller)"));
  mode_ = new QComboBox(this);
  mode_->setObjectName("robotSecurityMode");
  mode_->addItem(tr("Enforce: refuse invalid credentials"));
  mode_->addItem(tr("Permissive: connect unauthenticated, say why"));
  mode_->setCurrentIndex(base_.permissive ? 1 : 0);
  check_ = new QLabel(this);
  check_->setObjectName("robotSecurityCheck");
  check_->setWordWrap(true);
  check_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form->addRow(tr("Keystore:"), row);
  form->addRow(tr("Enclave:"), enclave_);
  form->addRow(tr("Security:"), mode_);
  form->addRow(QString(), check_);
  connect(keystore_, &QLineEdit::textChanged, this, &RobotSettingsDialog::checkSecurity);
  connect(enclave_, &QLineEdit::textChanged, this, &RobotSettingsDialog::checkSecurity);
  connect(mode_, &QComboBox::currentIndexChanged, this, &RobotSettingsDialog::checkSecurity);
  checkSecurity();
}

void RobotSettingsDialog::checkSecurity() {
  const RobotChoice c = choice();
  QString text;
  bool ok = true;
  try {
    if (!c.keystore.isEmpty()) RobotChoice::fromJson(c.toJson());  // the enclave path's form
    text = checkRobotSecurity(c);
    if (text.isEmpty()) text = ddsUnavailableReason();
    ok = !text.startsWith("UNAUTHENTICATED");
  } catch (const std::exception& e) {
    text = QString::fromStdString(e.what());
    ok = false;
  }
  check_->setText(text);
  check_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00020;"));
}

RobotChoice RobotSettingsDialog::choice() const {
  RobotChoice c = base_;
  c.ns = ns_->text().trimmed();
  c.stale_s = stale_->value();
  c.domain = domain_->value();
  c.keystore = keystore_->text().trimmed();
  c.enclave = enclave_->text().trimmed();
  c.permissive = mode_->currentIndex() == 1;
  return c;
}

RobotMenu::RobotMenu(Session* session, QMenuBar* bar, QWidget* window)
    : QObject(window), session_(session), window_(window) {
  menu_ = bar->addMenu(tr("&Robot"));
  menu_->setObjectName("robotMenu");
  menu_->setToolTipsVisible(true);
  auto* group = new QActionGroup(this);
  in_process_ = menu_->addAction(tr("&In-process (simulated robot)"));
  in_process_->setObjectName("robotInProcess");
  in_process_->setToolTip(tr("The scene's simulated robot and stereo head run in this process"));
  dds_ = menu_->addAction(tr("&DDS (grasp-robot or a ROS 2 robot)"));
  dds_->setObjectName("robotDds");
  for (QAction* a : {in_process_, dds_}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  menu_->addSeparator();
  settings_ = menu_->addAction(tr("DDS &settings..."));
  settings_->setObjectName("robotSettings");
  if (!ddsAvailable()) {
    for (QAction* a : {dds_, settings_}) {
      a->setEnabled(false);
      a->setToolTip(ddsUnavailableReason());
    }
  } else {
    dds_->setToolTip(
        tr("The scene's robot and stereo head in another process over DDS (run grasp-robot "
           "SCENE, or a ROS 2 driver with the same topics); its connection state is in the "
           "status bar"));
  }
  connect(in_process_, &QAction::triggered, this, [this] {
    RobotChoice c = session_->robotChoice();
    c.dds = false;
    session_->setRobotChoice(c);
  });
  connect(dds_, &QAction::triggered, this, [this] {
    RobotChoice c = session_->robotChoice();
    c.dds = true;
    session_->setRobotChoice(c);
  });
  connect(settings_, &QAction::triggered, this, [this] {
    RobotSettingsDialog d(session_->robotChoice(), window_);
    if (d.exec() == QDialog::Accepted) session_->setRobotChoice(d.choice());
  });
  connect(session_, &Session::robotChoiceChanged, this, &RobotMenu::showChoice);
  showChoice();
}

void RobotMenu::showChoice() {
  const bool dds = session_->robotChoice().dds;
  in_process_->setChecked(!dds);
  dds_->setChecked(dds);
  dds_->setText(tr("&DDS %1 (grasp-robot or a ROS 2 robot)").arg(session_->robotChoice().ns));
}

}  // namespace gw::app
