#include <QApplication>

#include "main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("Grasp Workbench");
  QApplication::setOrganizationName("GraspWorkbench");
  gw::app::MainWindow w;
  w.show();
  return app.exec();
}
