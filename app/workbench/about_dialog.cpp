// Help > About: the version and the licences of what the programs are built on (each licence
// as the Debian 12 package's copyright file gives it for the library's own code).
#include <opencv2/core/version.hpp>

#include <qcustomplot.h>
#include <Eigen/Core>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "help_windows.hpp"
#if __has_include(<CLI/Version.hpp>)
#include <CLI/Version.hpp>
#endif
#ifdef GW_HAVE_DDS
#include <dds/version.h>
#endif

namespace gw::app {

namespace {

struct Dependency {
  QString name, version, licence, used_for;
};

std::vector<Dependency> dependencies() {
  const QString eigen =
      QString("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION);
  const QString json = QString("%1.%2.%3")
                           .arg(NLOHMANN_JSON_VERSION_MAJOR)
                           .arg(NLOHMANN_JSON_VERSION_MINOR)
                           .arg(NLOHMANN_JSON_VERSION_PATCH);
#ifdef CLI11_VERSION
  const QString cli11 = CLI11_VERSION;
#else
  const QString cli11;
#endif
#ifdef GW_HAVE_DDS
  const QString dds = DDS_VERSION;
#else
  const QString dds = QObject::tr("not in this build");
#endif
  return {
      {"Qt", qVersion(), "LGPLv3 (or GPLv2 / GPLv3)", QObject::tr("the workbench's windows")},
      {"QCustomPlot", QCUSTOMPLOT_VERSION_STR, "GPLv3", QObject::tr("plots")},
      {"OpenCV", CV_VERSION, "Apache 2.0", QObject::tr("images, contours, GrabCut")},
      {"Eigen", eigen, "MPL 2.0", QObject::tr("linear algebra")},
      {"nlohmann/json", json, "MIT", QObject::tr("scenes, parameters, sessions")},
      {"CLI11", cli11, "BSD-3-Clause", QObject::tr("grasp-cli's options")},
      {"Eclipse Cyclone DDS", dds, "EPL 2.0 (or Eclipse Distribution Licence 1.0, BSD-3-Clause)",
       QObject::tr("remote robot and cameras")},
      {"giflib", QString(), "MIT", QObject::tr("GIF images")},
  };
}

}  // namespace

QString aboutText() {
  QString rows;
  for (const Dependency& d : dependencies())
    rows += QString("<tr><td><b>%1</b></td><td>%2</td><td>%3</td><td>%4</td></tr>")
                .arg(d.name, d.version.toHtmlEscaped(), d.licence.toHtmlEscaped(), d.used_for);
  return QObject::tr(
             "<h3>Grasp Workbench %1</h3>"
             "<p>Vision-guided grasping of planar objects with a two-finger gripper and an eye-in-hand "
             "stereo head, after R. Recatal&aacute; (2003), <i>Visual determination, tracking and execution "
             "of 2D grasps using a behavior-inspired approach</i>.</p>"
             "<p>Built on:</p><table cellpadding='3'>"
             "<tr><th align='left'>library</th><th align='left'>version</th><th align='left'>licence</th>"
             "<th align='left'>for</th></tr>%2</table>"
             "<p>QCustomPlot is GPLv3: a binary that links it is distributed under the GPLv3.</p>")
      .arg(QApplication::applicationVersion(), rows);
}

QDialog* openAbout(QWidget* parent) {
  auto* dlg = new QDialog(parent);
  dlg->setObjectName("aboutDialog");
  dlg->setWindowTitle(QObject::tr("About Grasp Workbench"));
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  auto* layout = new QVBoxLayout(dlg);
  auto* text = new QLabel(aboutText(), dlg);
  text->setObjectName("aboutText");
  text->setTextFormat(Qt::RichText);
  text->setWordWrap(true);
  text->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(text);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dlg);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dlg, &QDialog::close);
  layout->addWidget(buttons);
  dlg->resize(720, 420);
  dlg->show();
  return dlg;
}

}  // namespace gw::app
