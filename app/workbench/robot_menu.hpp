#pragma once
// The Robot menu: "In-process (simulated)" / "DDS (another process)" and "DDS settings..."
// (namespace, staleness time, domain, and the DDS Security keystore, enclave and mode, whose
// credentials the dialog checks as they are typed). It only edits the Session's robot choice and
// shows it; the connection state is in the status bar. Without Cyclone DDS in the
// build, the DDS entries are disabled and their tooltip says why.
#include <QDialog>
#include <QObject>

#include "session.hpp"

class QAction;
class QMenu;
class QMenuBar;
class QLineEdit;
class QDoubleSpinBox;
class QSpinBox;
class QComboBox;
class QFormLayout;
class QLabel;
class QWidget;

namespace gw::app {

/// Edits the DDS settings of a robot choice (the kind is kept).
class RobotSettingsDialog : public QDialog {
  Q_OBJECT
 public:
  RobotSettingsDialog(const RobotChoice& choice, QWidget* parent = nullptr);
  /// The choice with the edited namespace, staleness time, domain and security.
  RobotChoice choice() const;
  QLineEdit* namespaceEdit() const { return ns_; }
  QDoubleSpinBox* staleEdit() const { return stale_; }
  QSpinBox* domainEdit() const { return domain_; }
  QLineEdit* keystoreEdit() const { return keystore_; }
  QLineEdit* enclaveEdit() const { return enclave_; }
  QComboBox* securityModeEdit() const { return mode_; }
  /// The credentials' check: "DDS Security: enclave ... valid until ...", or why not.
  QLabel* securityCheck() const { return check_; }

 private:
  void addSecurityRows(QFormLayout* form);
  void checkSecurity();
  RobotChoice base_;
  QLineEdit* keystore_ = nullptr;
  QLineEdit* enclave_ = nullptr;
  QComboBox* mode_ = nullptr;
  QLabel* check_ = nullptr;
  QLineEdit* ns_ = nullptr;
  QDoubleSpinBox* stale_ = nullptr;
  QSpinBox* domain_ = nullptr;
};

class RobotMenu : public QObject {
  Q_OBJECT
 public:
  RobotMenu(Session* session, QMenuBar* bar, QWidget* window);
  QMenu* menu() const { return menu_; }
  QAction* inProcessAction() const { return in_process_; }
  QAction* ddsAction() const { return dds_; }
  QAction* settingsAction() const { return settings_; }

 private:
  void showChoice();
  Session* session_;
  QWidget* window_;
  QMenu* menu_ = nullptr;
  QAction* in_process_ = nullptr;
  QAction* dds_ = nullptr;
  QAction* settings_ = nullptr;
};

}  // namespace gw::app
