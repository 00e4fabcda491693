#include "param_change_benchmark.hpp"

#include <qcustomplot.h>
#include <QCoreApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "main_window.hpp"
#include "session.hpp"

namespace gw::app {
namespace {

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
  std::vector<double> data_ms, painted_ms, engine_ms, idle_ms, events_ms, repaint_ms;
  std::map<QString, std::vector<double>> dock_ms,
      replot_ms;  // dock repaint, QCustomPlot replot  // synchronous repaint of each visible dock
  for (int i = 0; i < n; ++i) {
    const double alpha = (i % 2 == 0) ? 150.0 : 160.0;
    QElapsedTimer t;
    t.start();
    session.editParameter("alpha_deg", gw::ParamValue(alpha));
    // Spin (no blocking wait) until the engine answered, so the figure is the latency itself.
    while (engine.busy() && t.elapsed() < 10000) QCoreApplication::processEvents(QEventLoop::AllEvents);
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

}  // namespace gw::app
