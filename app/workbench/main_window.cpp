#include "main_window.hpp"

#include <QLabel>

namespace gw::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Grasp Workbench");
  setCentralWidget(new QLabel("Grasp Workbench", this));
  resize(1280, 800);
}

}  // namespace gw::app
