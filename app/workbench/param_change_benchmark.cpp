#include "param_change_benchmark.hpp"

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <vector>

#include "main_window.hpp"
#include "session.hpp"
#include "teaching_docks.hpp"
#include "teaching_model.hpp"
#include "widgets/quality_map_plot.hpp"
#include "widgets/teaching_view.hpp"

namespace gw::app {
namespace {

QString dockTitle(QWidget* w) {
  for (; w; w = w->parentWidget())
    if (auto* d = qobject_cast<QDockWidget*>(w)) return d->windowTitle();
  return QStringLiteral("?");
}

/// q-quantile (nearest rank) of v, -1 when empty; median = quantile(v, 0.5).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}
double median(const std::vector<double>& v) { return quantile(v, 0.5); }

/// CPU time of the calling (GUI) thread, ms: the work of an edit, whatever the machine's load.
double guiThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

/// Teaching mode: a drag step (the next contour point) and a slider step, each until the
/// verdict and the overlays are updated and the view repainted.
void teachingBenchmark(MainWindow& w, Session& session, int n) {
  TeachingDock* dock = w.teachingDock();
  TeachingModel* m = session.teaching();
  if (!dock || !m->object() || !m->pointsValid()) return;
  const int points = static_cast<int>(m->object()->contours.front().points.size());
  std::vector<double> drag_ms, slider_ms;
  for (int i = 0; i < n; ++i) {
    QElapsedTimer t;
    t.start();
    m->setPoint(0, {0, (m->point(0).point + 3) % points});
    dock->view()->repaint();
    drag_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    t.restart();
    session.editParameter("gamma_px", gw::ParamValue(i % 2 ? 25.0 : 30.0));  // what a slider step does
    dock->view()->repaint();
    slider_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    while (session.engine()->busy()) QCoreApplication::processEvents(QEventLoop::AllEvents);
  }
  std::vector<double> map_ms;
  QualityMapDock* qd = w.qualityMapDock();
  QElapsedTimer wait;
  wait.start();
  while (qd && qd->isVisible() && (qd->computing() || !qd->plot()->map()) && wait.elapsed() < 120000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
  if (qd && qd->plot()->map()) {
    const auto map = std::make_shared<const QualityMap>(*qd->plot()->map());
    for (int i = 0; i < 5; ++i) {
      QElapsedTimer t;
      t.start();
      qd->plot()->setMap(map);
      qd->plot()->plot()->replot();
      map_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    std::printf(
        "  quality map (%zu x %zu cells): rebuild + replot on arrival median %.2f ms (computed off the GUI "
        "thread: %.1f ms CPU exhaustive, %.2f ms search)\n",
        map->samples.size(), map->samples.size(), median(map_ms), map->exhaustive_ms, map->search_ms);
  }
  std::printf(
      "  teaching mode (dock %s): drag step -> verdict, overlays, repaint median %.2f ms; "
      "slider step -> verdict median %.2f ms\n",
      dock->isVisible() && !dock->visibleRegion().isEmpty() ? "visible" : "hidden", median(drag_ms),
      median(slider_ms));
}

}  // namespace

int runParamChangeBenchmark(MainWindow& w, Session& session, int n) {
  EngineClient& engine = *session.engine();
  PlaybackController& s = *session.playback();
  engine.waitIdle(30000);
  if (!s.currentFrame()) {
    std::fprintf(stderr, "benchmark: no frame\n");
    return 1;
  }
  const FramePtr first = s.currentFrame();
  const auto& f = *first;
  std::vector<double> data_ms, painted_ms, forced_ms, cpu_ms, engine_ms, idle_ms, events_ms, repaint_ms;
  std::map<QString, std::vector<double>> dock_ms,
      replot_ms;  // dock repaint, QCustomPlot replot  // synchronous repaint of each visible dock
  for (int i = 0; i < n; ++i) {
    const double alpha = (i % 2 == 0) ? 150.0 : 160.0;
    QElapsedTimer t;
    t.start();
    const double cpu0 = guiThreadCpuMs();
    session.editParameter("alpha_deg", gw::ParamValue(alpha));
    // Wait in the event loop as the application does (blocking until the next event, not
    // spinning: a spin steals the engine's CPU on a loaded machine); the 1 ms timer only
    // bounds the wait. The figure is the latency itself.
    QTimer wake;
    wake.start(1);
    while (engine.busy() && t.elapsed() < 10000)
      QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
    wake.stop();
    data_ms.push_back(s.lastEditLatencyMs());
    const double t_idle = static_cast<double>(t.nsecsElapsed()) / 1e6;
    QCoreApplication::processEvents();  // queued plot replots and the paints they request
    // Every repaint still requested is done here: what the user sees is then up to date.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::UpdateRequest);
    const double t_events = static_cast<double>(t.nsecsElapsed()) / 1e6;
    painted_ms.push_back(t_events);
    cpu_ms.push_back(guiThreadCpuMs() - cpu0);
    idle_ms.push_back(t_idle);
    events_ms.push_back(t_events - t_idle);
    // For comparison with earlier figures: a forced synchronous repaint of the whole window
    // on top (it paints every visible dock a second time; the application never does this).
    w.repaint();
    forced_ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    repaint_ms.push_back(forced_ms.back() - t_events);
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
  std::printf("  edit -> all viewers' data updated median %.2f ms, p90 %.2f ms\n", median(data_ms),
              quantile(data_ms, 0.9));
  std::printf("  edit -> all viewers updated and repainted median %.2f ms, p90 %.2f ms\n", median(painted_ms),
              quantile(painted_ms, 0.9));
  std::printf("  the same plus a forced repaint of the whole window median %.2f ms, p90 %.2f ms\n",
              median(forced_ms), quantile(forced_ms, 0.9));
  std::printf("    GUI thread CPU time per edit (load-independent) median %.2f ms, p90 %.2f ms\n",
              median(cpu_ms), quantile(cpu_ms, 0.9));
  std::printf(
      "    of which: engine idle %.2f ms, pending events (plot replots, paints) %.2f ms; forced repaint %.2f "
      "ms\n",
      median(idle_ms), median(events_ms), median(repaint_ms));
  for (const auto& [name, v] : replot_ms)
    std::printf("    replot of plot %-18s median %.2f ms\n", name.toLocal8Bit().constData(), median(v));
  for (const auto& [title, v] : dock_ms)
    std::printf("    repaint of %-22s median %.2f ms\n", title.toLocal8Bit().constData(), median(v));
  teachingBenchmark(w, session, n);
  std::fflush(stdout);
  return 0;
}

}  // namespace gw::app
