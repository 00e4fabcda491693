#pragma once
#include <QMainWindow>

namespace gw::app {

/// Assembles docks and actions; owns no algorithm state (see Session).
class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace gw::app
