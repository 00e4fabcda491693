#include "widgets/robustness_plots.hpp"

#include <qcustomplot.h>
#include <QHBoxLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <algorithm>
#include <cmath>
#include <map>

#include "widgets/plot_export.hpp"

namespace gw::widgets {
namespace {

const QColor kColours[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44),
                           QColor(214, 39, 40), QColor(148, 103, 189)};

QCustomPlot* makePlot(QWidget* parent, const QString& title, const QString& x, const QString& y,
                      const QString& export_name) {
  auto* p = new QCustomPlot(parent);
  p->plotLayout()->insertRow(0);
  p->plotLayout()->addElement(0, 0, new QCPTextElement(p, title, QFont("sans", 9, QFont::Bold)));
  p->xAxis->setLabel(x);
  p->yAxis->setLabel(y);
  p->legend->setVisible(true);
  p->legend->setFont(QFont("sans", 8));
  p->setMinimumSize(120, 100);  // the dock must fit a 1366 px screen beside the others
  addPlotExportMenu(p, export_name);
  return p;
}

/// One line graph per distinct group value, y(noise) from `rows`.
template <class Row, class Group, class Value>
void lines(QCustomPlot* p, const std::vector<Row>& rows, Group group, Value value, const QString& name) {
  std::map<double, std::pair<QVector<double>, QVector<double>>> g;
  for (const Row& r : rows)
    if (std::isfinite(value(r))) {
      g[group(r)].first << r.noise_gray;
      g[group(r)].second << value(r);
    }
  int i = 0;
  for (const auto& [key, xy] : g) {
    QCPGraph* gr = p->addGraph();
    gr->setData(xy.first, xy.second);
    gr->setName(QStringLiteral("%1 %2").arg(name).arg(key));
    gr->setPen(QPen(kColours[i % 5], 2));
    gr->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
    ++i;
  }
}

}  // namespace

RobustnessPlots::RobustnessPlots(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 0, 0, 0);
  rate_ = makePlot(this, tr("Convergence rate vs noise"), tr("noise sigma (gray levels)"), tr("converged %"),
                   "convergence_rate");
  frames_ = makePlot(this, tr("Frames to converge"), tr("frames"), tr("runs"), "frames_histogram");
  starts_ = makePlot(this, tr("Start poses by outcome"), tr("start x offset (mm)"), tr("y offset (mm)"),
                     "start_poses");
  for (QCustomPlot* p : {rate_, frames_, starts_}) row->addWidget(p);
  clear();
}

void RobustnessPlots::clear() {
  for (QCustomPlot* p : {rate_, frames_, starts_}) {
    p->clearPlottables();
    p->replot();
  }
}

void RobustnessPlots::showClosedLoop(const std::vector<RobustnessSetting>& table,
                                     const std::vector<SweepRun>& runs, double start_x_m, double start_y_m) {
  clear();
  lines(
      rate_, table, [](const RobustnessSetting& s) { return s.lambda_per_s; },
      [](const RobustnessSetting& s) { return 100 * s.convergence_rate; }, "λ");
  rate_->rescaleAxes();
  rate_->yAxis->setRange(-5, 105);
  rate_->xAxis->scaleRange(1.15);

  std::vector<double> f;
  for (const SweepRun& r : runs)
    if (r.outcome == SweepOutcome::Converged) f.push_back(r.frames);
  if (!f.empty()) {
    const double lo = *std::min_element(f.begin(), f.end()), hi = *std::max_element(f.begin(), f.end());
    const int bins = 20;
    const double w = std::max(1.0, (hi - lo) / bins);
    QVector<double> keys, counts(bins, 0);
    for (int b = 0; b < bins; ++b) keys << lo + (b + 0.5) * w;
    for (double x : f) counts[std::min(bins - 1, static_cast<int>((x - lo) / w))] += 1;
    auto* bars = new QCPBars(frames_->xAxis, frames_->yAxis);
    bars->setData(keys, counts);
    bars->setWidth(w * 0.9);
    bars->setName(tr("%1 converged runs").arg(f.size()));
    bars->setBrush(kColours[0]);
    frames_->rescaleAxes();
    frames_->yAxis->setRangeLower(0);
    frames_->xAxis->scaleRange(1.1);
  }

  for (int k = 0; k < 4; ++k) {
    QCPGraph* g = starts_->addGraph();
    g->setName(QString::fromLatin1(toString(static_cast<SweepOutcome>(k))));
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, kColours[k], 6));
    for (const SweepRun& r : runs)
      if (static_cast<int>(r.outcome) == k)
        g->addData((r.c.start_x_m - start_x_m) * 1000, (r.c.start_y_m - start_y_m) * 1000);
  }
  starts_->rescaleAxes();
  starts_->xAxis->scaleRange(1.2);
  starts_->yAxis->scaleRange(1.2);
  for (QCustomPlot* p : {rate_, frames_, starts_}) p->replot();
}

void RobustnessPlots::showSearch(const std::vector<SearchSetting>& table) {
  clear();
  rate_->xAxis->setLabel(tr("noise sigma (gray levels)"));
  lines(
      rate_, table, [](const SearchSetting& s) { return s.blur_px; },
      [](const SearchSetting& s) { return 100 * s.success_rate; }, tr("blur px"));
  rate_->rescaleAxes();
  rate_->yAxis->setRange(-5, 105);
  rate_->xAxis->scaleRange(1.15);
  lines(
      frames_, table, [](const SearchSetting& s) { return s.blur_px; },
      [](const SearchSetting& s) { return s.quality_median; }, tr("blur px"));
  lines(
      starts_, table, [](const SearchSetting& s) { return s.blur_px; },
      [](const SearchSetting& s) { return s.shift_median_px; }, tr("blur px"));
  for (QCustomPlot* p : {frames_, starts_}) {
    p->rescaleAxes();
    p->xAxis->scaleRange(1.15);
    p->yAxis->scaleRange(1.2);
  }
  for (QCustomPlot* p : {rate_, frames_, starts_}) p->replot();
}

bool RobustnessPlots::exportTo(const QString& path) const {
  QSaveFile file(path);  // atomic: a temp file renamed on commit
  if (!file.open(QIODevice::WriteOnly)) return false;
  const QSize size = this->size().isEmpty() ? QSize(1200, 400) : this->size();
  if (path.endsWith(".pdf", Qt::CaseInsensitive)) {
    QPdfWriter pdf(&file);
    pdf.setPageSize(QPageSize(QSizeF(size.width(), size.height()), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(72);
    QPainter painter(&pdf);
    const_cast<RobustnessPlots*>(this)->render(&painter);
    painter.end();
  } else {
    QPixmap pm(size);
    pm.fill(Qt::white);
    const_cast<RobustnessPlots*>(this)->render(&pm);
    if (!pm.save(&file, "PNG")) return false;
  }
  return file.commit();
}

}  // namespace gw::widgets
