#include "widgets/histogram_plot.hpp"

#include <qcustomplot.h>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>

#include "widgets/plot_export.hpp"

namespace gw::widgets {

HistogramPlot::HistogramPlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout;
  side_box_ = new QComboBox(this);
  side_box_->addItems({tr("Left image"), tr("Right image")});
  auto* log_box = new QCheckBox(tr("log scale"), this);
  top->addWidget(side_box_);
  top->addWidget(log_box);
  info_ = new QLabel(this);
  info_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // never widens the window
  top->addWidget(info_, 1);
  layout->addLayout(top);
  plot_ = new QCustomPlot(this);
  plot_->xAxis->setLabel(tr("gray level"));
  plot_->yAxis->setLabel(tr("pixels"));
  plot_->setMinimumHeight(120);
  plot_->legend->setVisible(true);
  plot_->legend->setFont(QFont(font().family(), 8));
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  layout->addWidget(plot_, 1);
  addPlotExportMenu(plot_, "histogram");
  connect(side_box_, &QComboBox::activated, this, [this](int i) { setSide(i); });
  connect(log_box, &QCheckBox::toggled, this, [this](bool on) {
    log_ = on;
    rebuild();
  });
}

void HistogramPlot::setFrame(std::shared_ptr<const FrameResult> f) {
  frame_ = std::move(f);
  rebuild();
}

void HistogramPlot::setSide(int side) {
  side_ = std::clamp(side, 0, 1);
  side_box_->setCurrentIndex(side_);
  rebuild();
}

void HistogramPlot::restoreState(const nlohmann::json& j) {
  if (!j.is_object()) return;
  log_ = j.value("log", false);
  setSide(j.value("side", 0));
}

void HistogramPlot::rebuild() {
  plot_->clearPlottables();
  plot_->clearItems();
  shown_threshold_ = -1;
  const BinarizationResult* b = nullptr;
  if (frame_) b = side_ == 0 ? &frame_->left_perception.binarization : &frame_->right_perception.binarization;
  plot_->yAxis->setScaleType(log_ ? QCPAxis::stLogarithmic : QCPAxis::stLinear);
  if (!b || b->histogram.size() != 256) {
    info_->setText(tr("no image"));
    plot_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  QVector<double> x(256), y(256), ys;
  double ymax = 1;
  for (int i = 0; i < 256; ++i) {
    x[i] = i;
    y[i] = std::max(log_ ? 0.5 : 0.0, static_cast<double>(b->histogram[static_cast<std::size_t>(i)]));
    ymax = std::max(ymax, y[i]);
  }
  auto* bars = new QCPBars(plot_->xAxis, plot_->yAxis);
  bars->setWidth(1.0);
  bars->setData(x, y, true);
  bars->setPen(Qt::NoPen);
  bars->setBrush(QColor(90, 90, 110));
  bars->setName(tr("histogram"));
  if (b->smoothed_histogram.size() == 256) {
    ys.resize(256);
    for (int i = 0; i < 256; ++i)
      ys[i] = std::max(log_ ? 0.5 : 0.0, b->smoothed_histogram[static_cast<std::size_t>(i)]);
    QCPGraph* g = plot_->addGraph();
    g->setData(x, ys, true);
    g->setPen(QPen(QColor(20, 120, 220), 1.5));
    g->setName(tr("smoothed (%1 passes)").arg(b->smoothing_iterations));
  }
  auto vline = [&](double at, QColor c, Qt::PenStyle style) {
    auto* l = new QCPItemStraightLine(plot_);
    l->point1->setCoords(at, 0.5);
    l->point2->setCoords(at, 1);
    l->setPen(QPen(c, 1.6, style));
  };
  if (b->threshold >= 0) {
    vline(b->threshold, QColor(220, 0, 0), Qt::SolidLine);
    shown_threshold_ = b->threshold;
  }
  if (b->mode_low >= 0) vline(b->mode_low, QColor(0, 150, 60), Qt::DashLine);
  if (b->mode_high >= 0) vline(b->mode_high, QColor(0, 150, 60), Qt::DashLine);
  const QString not_bimodal = b->bimodal ? QString() : tr(", <b style='color:#c86400'>not bimodal</b>");
  if (b->threshold >= 0)
    info_->setText(tr("<span style='color:#dc0000'>| threshold %1</span> (%2)%3 · <span "
                      "style='color:#009640'>modes %4, %5</span>")
                       .arg(b->threshold)
                       .arg(QString::fromStdString(b->method))
                       .arg(not_bimodal)
                       .arg(b->mode_low)
                       .arg(b->mode_high));
  else  // segmented without a gray threshold (border model): the histogram is shown for reference
    info_->setText(tr("no gray threshold: %1%2").arg(QString::fromStdString(b->method)).arg(not_bimodal));
  plot_->xAxis->setRange(-1, 256);
  plot_->yAxis->setRange(log_ ? 0.5 : 0, ymax * 1.08);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

QString HistogramPlot::infoText() const { return info_->text(); }

}  // namespace gw::widgets
