// grasp-workbench [FILE|FOLDER|SCENE|SESSION|camera:N] [options]
//   (no argument: the simulated default scene samples/scenes/default.json)
//   --play                      start playing at once
//   --fps N                     playback rate (default 30)
//   --screenshot FILE           grab the main window to FILE (PNG) before quitting
//   --quit-after-ms N           quit after N ms (with --screenshot: grab then quit)
//   --benchmark-param-change N  N parameter edits; prints the edit -> all viewers updated latency
//   --report-cpu                at quit, print the CPU time of the GUI thread and of the process
//   --no-settings               ignore the saved layout (reproducible screenshots)
//   --param NAME=VALUE          a parameter edit (repeatable; as the panel makes it, undoable)
//   --dock NAME                 with --quit-after-ms: float dock NAME (object name, e.g. contour)
//                               at 1300 x 720, raised; --screenshot then grabs that dock
//   --robot in-process|dds      the scene's robot in this process (default) or over DDS
//   --robot-ns NS, --robot-stale S  DDS namespace (default /robot1), staleness time (s)
//   --raise-docks NAMES         show and raise the docks with these object names (e.g. teaching,qualityMap)
//   --guided-demo STEP          open Help > Guided demo at step STEP (1 = first)
//   --trigger IDS               trigger the actions with these ids (object names, e.g. helpShortcuts)
//                               once the first frame is shown; --screenshot draws their dialogs
//   --benchmark-dataset DIR     run the Benchmark dock on a Jacquard-format dataset (raised)
//   --benchmark-row N           with it: open row N (its view and ground-truth grasps) when done
#include <unistd.h>
#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QMenu>
#include <QPainter>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include "benchmark_dock.hpp"
#include "common/install_layout.hpp"
#include "cpu_time.hpp"
#include "docks.hpp"
#include "guided_demo.hpp"
#include "main_window.hpp"
#include "param_change_benchmark.hpp"
#include "session.hpp"
#include "widgets/image_panel.hpp"
#ifdef GW_HAVE_DDS
#include "middleware/dds_frame_source.hpp"
#endif
#include "workbench_actions.hpp"

namespace {

/// --layers: turns on the named overlay layers in both image docks.
void showLayers(gw::app::MainWindow& w, const QString& ids) {
  for (const QString& id : ids.split(',', Qt::SkipEmptyParts))
    for (int side = 0; side < 2; ++side)
      for (QAction* a : w.imageDock(side)->panel()->layersMenu()->actions())
        if (a->objectName() == id.trimmed()) a->setChecked(true);
}

/// --report-cpu: the CPU time of the GUI thread and of the process since construction.
class CpuReport {
 public:
  CpuReport() : proc0_(gw::app::processCpuSeconds()), gui0_(gw::app::mainThreadCpuSeconds()) {
    wall_.start();
  }
  void print(const gw::app::PlaybackController& p) const {
    const double secs = static_cast<double>(wall_.elapsed()) / 1000.0;
    const double gui = gw::app::mainThreadCpuSeconds() - gui0_;
    const double proc = gw::app::processCpuSeconds() - proc0_;
    const gw::app::FramePtr f = p.currentFrame();
    std::printf(
        "cpu over %.1f s wall, %d frames kept (last frame %d): GUI thread %.2f s = %.1f%% of one core; "
        "whole process (GUI + engine) %.2f s = %.1f%%\n",
        secs, p.historySize(), f ? f->frame_index : -1, gui, 100 * gui / secs, proc, 100 * proc / secs);
  }

 private:
  QElapsedTimer wall_;
  double proc0_, gui0_;
};

/// --param NAME=VALUE edits, each as the panel makes it; false (message printed) on a bad one.
bool applyParamOptions(gw::app::Session& session, const QStringList& values) {
  for (const QString& pv : values) {
    const qsizetype eq = pv.indexOf('=');
    const std::string name = pv.left(eq).toStdString();
    if (eq <= 0 || !session.parameters().has(name)) {
      std::fprintf(stderr, "--param expects NAME=VALUE of a known parameter, got '%s'\n", qPrintable(pv));
      return false;
    }
    gw::ParameterSet probe = session.parameters();
    try {
      probe.setFromText(name, pv.mid(eq + 1).toStdString());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "--param %s: %s\n", qPrintable(pv), e.what());
      return false;
    }
    session.editParameter(QString::fromStdString(name), probe.value(name));
  }
  return true;
}

/// --dock NAME: that dock floating at 1300 x 720 and raised (nullptr when there is none).
QDockWidget* floatDock(gw::app::MainWindow& w, const QString& name) {
  QDockWidget* d = w.floatDock(name);
  if (!d) std::fprintf(stderr, "--dock: no dock named '%s'\n", qPrintable(name));
  return d;
}

/// --robot, --robot-ns, --robot-stale: the session's robot choice; false (message on
/// stderr) when refused.
bool applyRobotOptions(const QCommandLineParser& cli, const QCommandLineOption& kind_opt,
                       const QCommandLineOption& ns_opt, const QCommandLineOption& stale_opt,
                       gw::app::Session& session) {
  if (!cli.isSet(kind_opt) && !cli.isSet(ns_opt) && !cli.isSet(stale_opt)) return true;
  gw::app::RobotChoice c;
  const QString kind = cli.value(kind_opt);
  c.dds = kind == "dds";
  if (cli.isSet(ns_opt)) c.ns = cli.value(ns_opt);
  bool ok = true;
  if (cli.isSet(stale_opt)) c.stale_s = cli.value(stale_opt).toDouble(&ok);
  try {
    if (cli.isSet(kind_opt) && kind != "dds" && kind != "in-process")
      throw std::runtime_error("must be in-process or dds, not '" + kind.toStdString() + "'");
    if (!ok) throw std::runtime_error("--robot-stale expects a number of seconds");
    if (c.dds && !gw::app::ddsAvailable())
      throw std::runtime_error(gw::app::ddsUnavailableReason().toStdString());
    gw::app::RobotChoice::fromJson(c.toJson());  // namespace and staleness checks
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grasp-workbench: --robot: %s\n", e.what());
    return false;
  }
  session.setRobotChoice(c);
  return true;
}

/// --raise-docks: shows and raises the docks named (ids, comma-separated).
void raiseDocks(gw::app::MainWindow& w, const QString& names) {
  for (const QString& n : names.split(',', Qt::SkipEmptyParts))
    if (!w.raiseDock(n.trimmed())) std::fprintf(stderr, "--raise-docks: no dock named '%s'\n", qPrintable(n));
}

/// --guided-demo STEP: opens the demo at that step once the first frame is there.
void openDemoWhenReady(gw::app::MainWindow& w, gw::app::Session& session, int step) {
  QTimer::singleShot(0, &session, [&w, &session, step] {
    session.engine()->waitIdle(30000);
    if (gw::app::GuidedDemoDialog* d = w.actions()->openGuidedDemo()) {
      d->goTo(std::max(1, step) - 1);
      d->move(w.geometry().topLeft() + QPoint(40, 80));
    }
  });
}

/// --trigger: triggers the actions with these object names once the first frame is there.
void triggerWhenReady(gw::app::MainWindow& w, gw::app::Session& session, const QString& ids) {
  QTimer::singleShot(0, &session, [&w, &session, ids] {
    session.engine()->waitIdle(30000);
    for (const QString& id : ids.split(',', Qt::SkipEmptyParts)) {
      if (QAction* a = w.findChild<QAction*>(id.trimmed()))
        a->trigger();
      else
        std::fprintf(stderr, "--trigger: no action with id %s\n", qPrintable(id));
    }
  });
}

/// --guided-demo, --trigger: the windows to open once the first frame is shown.
void openRequestedWindows(const QCommandLineParser& cli, const QCommandLineOption& demo,
                          const QCommandLineOption& trigger, gw::app::MainWindow& w,
                          gw::app::Session& session) {
  if (cli.isSet(demo)) openDemoWhenReady(w, session, cli.value(demo).toInt());
  if (cli.isSet(trigger)) triggerWhenReady(w, session, cli.value(trigger));
}

/// --benchmark-dataset: fills the Benchmark dock with `dir` and runs it once the first frame is
/// shown; when it finished, row `row` (>= 0) is opened as a click on it would.
void runBenchmarkWhenReady(gw::app::MainWindow& w, gw::app::Session& session, const QString& dir, int row) {
  QTimer::singleShot(0, &session, [&w, &session, dir, row] {
    session.engine()->waitIdle(30000);
    gw::app::BenchmarkDock* d = w.benchmarkDock();
    d->datasetEdit()->setText(dir);
    d->show();
    d->raise();
    if (row >= 0)
      QObject::connect(
          session.benchmark(), &gw::app::BenchmarkRunner::finished, d, [d, row] { d->openRow(row); },
          Qt::SingleShotConnection);
    d->start();
  });
}

/// --screenshot: the floated dock (--dock), else the window with open dialogs (the guided demo) drawn where
/// they are over it.
void saveScreenshot(gw::app::MainWindow& w, QDockWidget* dock, const QString& path) {
  QPixmap shot = dock ? dock->grab() : w.grab();
  if (!dock) {
    QPainter painter(&shot);
    for (QWidget* top : QApplication::topLevelWidgets())
      if (top != &w && top->isVisible() && qobject_cast<QDialog*>(top))
        painter.drawPixmap(top->frameGeometry().topLeft() - w.geometry().topLeft(), top->grab());
  }
  if (!shot.save(path)) std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
}

/// Layout and recent files in a fresh per-process file (reproducible screenshots and runs).
void useTemporarySettings() {
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                     QDir::temp().filePath("gw-workbench-settings-" + QString::number(getpid())));
}

/// The sources beyond the core's: "dds:/left/image_raw,/right/image_raw" with Cyclone DDS.
void registerSources() {
#ifdef GW_HAVE_DDS
  gw::dds::registerDdsSource();
#endif
}

void setIdentity() {
  QApplication::setApplicationName("Grasp Workbench");
  QApplication::setOrganizationName("GraspWorkbench");
  QApplication::setApplicationVersion(gw::versionString());
}

/// --help and --version print and exit: they need no display (over ssh, in a script), so
/// without a chosen Qt platform they run offscreen.
void noDisplayForHelpOrVersion(int argc, char** argv) {
  if (qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) return;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--help" || a == "-h" || a == "-?" || a == "--help-all" || a == "--version" || a == "-v") {
      qputenv("QT_QPA_PLATFORM", "offscreen");
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  noDisplayForHelpOrVersion(argc, argv);
  QApplication app(argc, argv);
  registerSources();
  setIdentity();

  QCommandLineParser cli;
  cli.setApplicationDescription("Grasp Workbench: visual determination, tracking and execution of 2D grasps");
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument("source",
                            "image, sequence folder, video, scene (.json), session (.gwsession), camera:N or "
                            "dds:LEFT_TOPIC,RIGHT_TOPIC");
  QCommandLineOption play_opt("play", "start playing");
  QCommandLineOption fps_opt("fps", "playback rate", "N", "30");
  QCommandLineOption shot_opt("screenshot", "grab the window to FILE before quitting", "FILE");
  QCommandLineOption quit_opt("quit-after-ms", "quit after N ms", "N");
  QCommandLineOption bench_opt("benchmark-param-change", "measure N parameter edits", "N");
  QCommandLineOption cpu_opt("report-cpu", "print CPU use at quit");
  QCommandLineOption nosettings_opt("no-settings", "ignore the saved layout and recent files");
  QCommandLineOption layer_opt(
      "layers", "comma-separated overlay layers to show in addition (e.g. mask,candidates)", "IDS");
  QCommandLineOption param_opt("param", "parameter edit NAME=VALUE (repeatable)", "NAME=VALUE"),
      dock_opt("dock", "float dock NAME, raised (--screenshot grabs it)", "NAME");
  QCommandLineOption robot_opt("robot", "the scene's robot: in-process (default) or dds", "KIND");
  QCommandLineOption robot_ns_opt("robot-ns", "DDS: ROS namespace of the robot (default /robot1)", "NS");
  QCommandLineOption robot_stale_opt("robot-stale", "DDS: stop when the robot's state is older (s)", "S");
  QCommandLineOption raise_opt("raise-docks", "show and raise these docks (object names)", "NAMES"),
      demo_opt("guided-demo", "open the guided demo at step STEP (1 = first)", "STEP"),
      trigger_opt("trigger", "trigger the actions with these ids once the first frame is shown", "IDS");
  QCommandLineOption bench_dir_opt("benchmark-dataset", "run the Benchmark dock on dataset DIR", "DIR"),
      bench_row_opt("benchmark-row", "with --benchmark-dataset: open row N when done", "N", "-1");
  cli.addOptions({play_opt, fps_opt, shot_opt, quit_opt, bench_opt, cpu_opt, nosettings_opt, layer_opt,
                  param_opt, dock_opt, robot_opt, robot_ns_opt, robot_stale_opt, raise_opt, demo_opt,
                  trigger_opt, bench_dir_opt, bench_row_opt});
  cli.process(app);
  if (cli.isSet(nosettings_opt) || cli.isSet(shot_opt) || cli.isSet(bench_opt)) useTemporarySettings();

  gw::app::Session session;
  gw::app::MainWindow w(&session);
  session.playback()->setFps(cli.value(fps_opt).toDouble());
  w.show();

  if (!applyRobotOptions(cli, robot_opt, robot_ns_opt, robot_stale_opt, session)) return 2;
  const QStringList args = cli.positionalArguments();
  if (args.isEmpty())
    w.actions()->openPath(QString::fromStdString(gw::samplesDir()) + "/scenes/default.json");
  else
    w.actions()->openPath(args.front());
  if (cli.isSet(layer_opt)) showLayers(w, cli.value(layer_opt));
  if (!applyParamOptions(session, cli.values(param_opt))) return 2;
  if (cli.isSet(raise_opt)) raiseDocks(w, cli.value(raise_opt));
  openRequestedWindows(cli, demo_opt, trigger_opt, w, session);
  if (cli.isSet(bench_dir_opt))
    runBenchmarkWhenReady(w, session, cli.value(bench_dir_opt), cli.value(bench_row_opt).toInt());

  if (cli.isSet(bench_opt))
    return gw::app::runParamChangeBenchmark(w, session, std::max(1, cli.value(bench_opt).toInt()));
  if (cli.isSet(play_opt))
    QTimer::singleShot(0, &session, [&] {
      session.engine()->waitIdle(30000);
      session.playback()->play();
    });
  const CpuReport cpu;
  if (cli.isSet(quit_opt)) {
    QDockWidget* shot_dock = cli.isSet(dock_opt) ? floatDock(w, cli.value(dock_opt)) : nullptr;
    QTimer::singleShot(cli.value(quit_opt).toInt(), &w, [&, shot_dock] {
      session.playback()->pause();
      session.engine()->waitIdle(5000);
      if (cli.isSet(shot_opt)) {
        QCoreApplication::processEvents();
        saveScreenshot(w, shot_dock, cli.value(shot_opt));
      }
      if (cli.isSet(cpu_opt)) cpu.print(*session.playback());
      QApplication::quit();
    });
  }
  return app.exec();
}
