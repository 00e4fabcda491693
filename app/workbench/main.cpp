// grasp-workbench [FILE|FOLDER|SCENE|SESSION|camera:N] [options]
//   (no argument: the simulated default scene samples/scenes/default.json)
//   --play                      start playing at once
//   --fps N                     playback rate (default 30)
//   --screenshot FILE           grab the main window to FILE (PNG) before quitting
//   --quit-after-ms N           quit after N ms (with --screenshot: grab then quit)
//   --benchmark-param-change N  N parameter edits; prints the edit -> all viewers updated latency
//   --report-cpu                at quit, print the CPU time of the GUI thread and of the process
//   --no-settings               ignore the saved layout (reproducible screenshots)
#include <unistd.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <qcustomplot.h>
#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QSettings>

#include "docks.hpp"
#include "main_window.hpp"
#include "session.hpp"
#include "widgets/image_panel.hpp"
#ifdef GW_HAVE_DDS
#include "middleware/dds_frame_source.hpp"
#endif

namespace {

/// utime + stime in seconds from a /proc stat file.
double cpuSeconds(const std::string& stat_path) {
  std::ifstream in(stat_path);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  const auto close = s.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(s.substr(close + 2));
  std::string tok;
  std::vector<std::string> f;
  while (rest >> tok) f.push_back(tok);
  if (f.size() < 13) return -1;
  return (std::stod(f[11]) + std::stod(f[12])) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

QString dockTitle(QWidget* w) {
  for (; w; w = w->parentWidget())
    if (auto* d = qobject_cast<QDockWidget*>(w)) return d->windowTitle();
  return QStringLiteral("?");
}

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int runBenchmark(gw::app::MainWindow& w, gw::app::Session& s, int n) {
  s.waitIdle(30000);
  if (!s.currentFrame()) {
    std::fprintf(stderr, "benchmark: no frame\n");
    return 1;
  }
  const gw::app::FramePtr first = s.currentFrame();
  const auto& f = *first;
  std::vector<double> data_ms, painted_ms, engine_ms, idle_ms, events_ms, repaint_ms;
  std::map<QString, std::vector<double>> dock_ms,
      replot_ms;  // dock repaint, QCustomPlot replot  // synchronous repaint of each visible dock
  for (int i = 0; i < n; ++i) {
    const double alpha = (i % 2 == 0) ? 150.0 : 160.0;
    QElapsedTimer t;
    t.start();
    s.editParameter("alpha_deg", gw::ParamValue(alpha));
    // Spin (no blocking wait) until the engine answered, so the figure is the latency itself.
    while (s.busy() && t.elapsed() < 10000) QCoreApplication::processEvents(QEventLoop::AllEvents);
    data_ms.push_back(s.lastEditLatencyMs());
    const double t_idle = static_cast<double>(t.nsecsElapsed()) / 1e6;
    QCoreApplication::processEvents();  // queued plot replots
    const double t_events = static_cast<double>(t.nsecsElapsed()) / 1e6;
    w.repaint();  // synchronous paint of every visible dock
    painted_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    idle_ms.push_back(t_idle);
    events_ms.push_back(t_events - t_idle);
    repaint_ms.push_back(painted_ms.back() - t_events);
    if (auto cur = s.currentFrame()) engine_ms.push_back(cur->timings.total_ms);
    for (QCustomPlot* plot : w.findChildren<QCustomPlot*>())
      if (plot->isVisible() && !plot->visibleRegion().isEmpty())
        replot_ms[dockTitle(plot)].push_back(plot->replotTime(false));
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
      if (!d->isVisible() || d->visibleRegion().isEmpty()) continue;
      QElapsedTimer td;
      td.start();
      d->repaint();
      dock_ms[d->windowTitle()].push_back(static_cast<double>(td.nsecsElapsed()) / 1e6);
    }
  }
  std::printf("benchmark-param-change: %d edits of alpha_deg on a %dx%d %s frame\n", n, f.left_gray.cols,
              f.left_gray.rows, f.right_gray.empty() ? "mono" : "stereo");
  std::printf("  engine reprocess (worker thread) median %.2f ms\n", median(engine_ms));
  std::printf("  edit -> all viewers' data updated median %.2f ms\n", median(data_ms));
  std::printf("  edit -> all viewers updated and repainted median %.2f ms\n", median(painted_ms));
  std::printf(
      "    of which: engine idle %.2f ms, pending events (plot replots) %.2f ms, window repaint %.2f ms\n",
      median(idle_ms), median(events_ms), median(repaint_ms));
  for (const auto& [name, v] : replot_ms)
    std::printf("    replot of plot %-18s median %.2f ms\n", name.toLocal8Bit().constData(), median(v));
  for (const auto& [title, v] : dock_ms)
    std::printf("    repaint of %-22s median %.2f ms\n", title.toLocal8Bit().constData(), median(v));
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
#ifdef GW_HAVE_DDS
  gw::dds::registerDdsSource();  // sources "dds:/left/image_raw,/right/image_raw"
#endif
  QApplication::setApplicationName("Grasp Workbench");
  QApplication::setOrganizationName("GraspWorkbench");
  QApplication::setApplicationVersion("0.1.0");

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
  cli.addOptions({play_opt, fps_opt, shot_opt, quit_opt, bench_opt, cpu_opt, nosettings_opt, layer_opt});
  cli.process(app);
  if (cli.isSet(nosettings_opt) || cli.isSet(shot_opt) || cli.isSet(bench_opt)) {
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                       QDir::temp().filePath("gw-workbench-settings-" + QString::number(getpid())));
  }

  gw::app::Session session;
  gw::app::MainWindow w(&session);
  session.setFps(cli.value(fps_opt).toDouble());
  w.show();

  const QStringList args = cli.positionalArguments();
  if (args.isEmpty())
    w.openPath(QString(GW_SAMPLES_DIR) + "/scenes/default.json");
  else
    w.openPath(args.front());
  if (cli.isSet(layer_opt)) {
    for (const QString& id : cli.value(layer_opt).split(',', Qt::SkipEmptyParts))
      for (int side = 0; side < 2; ++side)
        for (QAction* a : w.imageDock(side)->panel()->layersMenu()->actions())
          if (a->objectName() == id.trimmed()) a->setChecked(true);
  }

  if (cli.isSet(bench_opt)) return runBenchmark(w, session, std::max(1, cli.value(bench_opt).toInt()));
  if (cli.isSet(play_opt))
    QTimer::singleShot(0, &session, [&] {
      session.waitIdle(30000);
      session.play();
    });

  QElapsedTimer wall;
  wall.start();
  const double cpu0_proc = cpuSeconds("/proc/self/stat");
  const double cpu0_gui = cpuSeconds("/proc/self/task/" + std::to_string(getpid()) + "/stat");
  if (cli.isSet(quit_opt)) {
    const int ms = cli.value(quit_opt).toInt();
    QTimer::singleShot(ms, &w, [&] {
      session.pause();
      session.waitIdle(5000);
      if (cli.isSet(shot_opt)) {
        QCoreApplication::processEvents();
        if (!w.grab().save(cli.value(shot_opt)))
          std::fprintf(stderr, "cannot write %s\n", qPrintable(cli.value(shot_opt)));
      }
      if (cli.isSet(cpu_opt)) {
        const double secs = static_cast<double>(wall.elapsed()) / 1000.0;
        const double gui = cpuSeconds("/proc/self/task/" + std::to_string(getpid()) + "/stat") - cpu0_gui;
        const double proc = cpuSeconds("/proc/self/stat") - cpu0_proc;
        std::printf(
            "cpu over %.1f s wall, %d frames kept (last frame %d): GUI thread %.2f s = %.1f%% of one core; "
            "whole process (GUI + engine) %.2f s = %.1f%%\n",
            secs, session.historySize(), session.currentFrame() ? session.currentFrame()->frame_index : -1,
            gui, 100 * gui / secs, proc, 100 * proc / secs);
      }
      QApplication::quit();
    });
  }
  return app.exec();
}
