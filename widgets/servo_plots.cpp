#include "widgets/servo_plots.hpp"

#include <qcustomplot.h>
#include <QHBoxLayout>
#include <QVBoxLayout>

#include "widgets/plot_export.hpp"

namespace gw::widgets {

namespace {
QCustomPlot* makePlot(QWidget* parent, const QString& name) {
  auto* p = new QCustomPlot(parent);
  p->setMinimumHeight(110);
  p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  p->legend->setVisible(true);
  p->legend->setFont(QFont(parent->font().family(), 7));
  p->legend->setRowSpacing(-3);
  addPlotExportMenu(p, name);
  return p;
}
const QColor kColors[6] = {QColor(220, 40, 40), QColor(30, 150, 30),  QColor(30, 80, 220),
                           QColor(230, 140, 0), QColor(150, 40, 180), QColor(0, 160, 170)};
}  // namespace

VelocityPlot::VelocityPlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  vel_ = makePlot(this, "velocity_screw");
  err_ = makePlot(this, "feature_error");
  layout->addWidget(vel_, 3);
  layout->addWidget(err_, 2);
  vel_->xAxis->setLabel(tr("time (s)"));
  vel_->yAxis->setLabel(tr("linear (m/s)"));
  vel_->yAxis2->setVisible(true);
  vel_->yAxis2->setLabel(tr("angular (rad/s)"));
  const char* names[6] = {"vx", "vy", "vz", "ωx", "ωy", "ωz"};
  for (int i = 0; i < 6; ++i) {
    QCPGraph* g = vel_->addGraph(vel_->xAxis, i < 3 ? vel_->yAxis : vel_->yAxis2);
    QPen pen(kColors[i], 1.5);
    if (i >= 3) pen.setStyle(Qt::DashLine);
    g->setPen(pen);
    g->setName(QString::fromUtf8(names[i]));
  }
  err_->xAxis->setLabel(tr("time (s)"));
  err_->yAxis->setLabel(tr("||s - s*||"));
  err_->yAxis2->setVisible(true);
  err_->yAxis2->setLabel(tr("max pixel error (px)"));
  err_->addGraph()->setName(tr("feature error norm"));
  err_->graph(0)->setPen(QPen(QColor(20, 20, 20), 1.5));
  err_->addGraph(err_->xAxis, err_->yAxis2)->setName(tr("pixel error"));
  err_->graph(1)->setPen(QPen(QColor(200, 60, 0), 1.2, Qt::DashLine));
}

void VelocityPlot::setHistory(const FrameHistory& h, int current) {
  const int n = std::min(current + 1, static_cast<int>(h.size()));
  QVector<double> t, v[6], e, px;
  t.reserve(n);
  for (int i = 0; i < n; ++i) {
    const FrameResult& f = *h[static_cast<std::size_t>(i)];
    if (!f.control_ran) continue;
    t.push_back(f.time_s);
    for (int k = 0; k < 6; ++k) v[k].push_back(f.control.velocity[k]);
    e.push_back(f.control.error_norm);
    px.push_back(f.control.pixel_error_px);
  }
  samples_ = static_cast<int>(t.size());
  for (int k = 0; k < 6; ++k) vel_->graph(k)->setData(t, v[k], true);
  err_->graph(0)->setData(t, e, true);
  err_->graph(1)->setData(t, px, true);
  if (!t.isEmpty()) {
    vel_->rescaleAxes();
    err_->rescaleAxes();
    // Symmetric ranges around 0 for the screw.
    for (QCPAxis* a : {vel_->yAxis, vel_->yAxis2}) {
      const double m = std::max({std::abs(a->range().lower), std::abs(a->range().upper), 1e-4}) * 1.1;
      a->setRange(-m, m);
    }
    err_->yAxis->setRangeLower(0);
    err_->yAxis2->setRangeLower(0);
  }
  vel_->replot(QCustomPlot::rpQueuedReplot);
  err_->replot(QCustomPlot::rpQueuedReplot);
}

TrajectoryPlot::TrajectoryPlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  for (int s = 0; s < 2; ++s) {
    QCustomPlot* p = makePlot(this, s == 0 ? "trajectory_left" : "trajectory_right");
    p->xAxis->setLabel(s == 0 ? tr("left image u (px)") : tr("right image u (px)"));
    p->yAxis->setLabel(tr("v (px)"));
    p->yAxis->setRangeReversed(true);  // v down, as in the image
    for (int k = 0; k < 2; ++k) {
      auto* c = new QCPCurve(p->xAxis, p->yAxis);
      c->setPen(QPen(k == 0 ? QColor(220, 50, 50) : QColor(40, 100, 230), 1.5));
      c->setName(k == 0 ? "p1" : "p2");
    }
    for (int k = 0; k < 2; ++k) {  // current positions
      QCPGraph* g = p->addGraph();
      g->setLineStyle(QCPGraph::lsNone);
      g->setScatterStyle(
          QCPScatterStyle(QCPScatterStyle::ssDisc, k == 0 ? QColor(220, 50, 50) : QColor(40, 100, 230), 7));
      g->removeFromLegend();
    }
    for (int k = 0; k < 2; ++k) {                  // targets p1*, p2* (one marker per computed target)
      auto* c = new QCPCurve(p->xAxis, p->yAxis);  // a curve: u is not monotonic in time
      const QColor col = k == 0 ? QColor(220, 50, 50) : QColor(40, 100, 230);
      c->setLineStyle(QCPCurve::lsNone);
      c->setPen(QPen(col, 2.0));
      c->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(col, 2.0), Qt::NoBrush, 10));
      c->setName(k == 0 ? "p1*" : "p2*");
      target_curves_[s][k] = c;
    }
    plots_[s] = p;
    layout->addWidget(p, 1);
  }
}

void TrajectoryPlot::setHistory(const FrameHistory& h, int current) {
  const int n = std::min(current + 1, static_cast<int>(h.size()));
  for (int s = 0; s < 2; ++s) {
    QCustomPlot* p = plots_[s];
    QVector<double> u[2], v[2], tu[2], tv[2];
    double w = 640, hgt = 480;
    for (int i = 0; i < n; ++i) {
      const FrameResult& f = *h[static_cast<std::size_t>(i)];
      const cv::Mat& img = s == 0 ? f.left_gray : f.right_gray;
      if (!img.empty()) {
        w = img.cols;
        hgt = img.rows;
      }
      if (f.target_ran && f.target.valid()) {
        const auto& t = f.target.target_px[static_cast<std::size_t>(s)];
        const bool finite = std::isfinite(t[0].x + t[0].y + t[1].x + t[1].y);
        const bool same = !tu[0].isEmpty() && tu[0].back() == t[0].x && tv[0].back() == t[0].y &&
                          tu[1].back() == t[1].x && tv[1].back() == t[1].y;
        if (finite && !same)
          for (int k = 0; k < 2; ++k) {
            tu[k].push_back(t[static_cast<std::size_t>(k)].x);
            tv[k].push_back(t[static_cast<std::size_t>(k)].y);
          }
      }
      const ImageGrasp& g = f.grasp[static_cast<std::size_t>(s)];
      if (!g.valid) continue;
      u[0].push_back(g.p1_px.x);
      v[0].push_back(g.p1_px.y);
      u[1].push_back(g.p2_px.x);
      v[1].push_back(g.p2_px.y);
    }
    for (int k = 0; k < 2; ++k) {
      static_cast<QCPCurve*>(p->plottable(k))->setData(u[k], v[k]);  // p1, p2 paths (plottables 0, 1)
      QVector<double> cu, cv_;
      if (!u[k].isEmpty()) {
        cu.push_back(u[k].back());
        cv_.push_back(v[k].back());
      }
      p->graph(k)->setData(cu, cv_);
      target_curves_[s][k]->setData(tu[k], tv[k]);
    }
    p->xAxis->setRange(0, w);
    p->yAxis->setRange(0, hgt);
    p->replot(QCustomPlot::rpQueuedReplot);
  }
}

}  // namespace gw::widgets
