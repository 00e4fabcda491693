#include "widgets/quality_map_plot.hpp"

#include <qcustomplot.h>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "grasp/quality_map_drawing.hpp"

namespace gw::widgets {
namespace {

// Cell values: stable pairs in [0, 1] (normalised quality), failing pairs 1 + label.
constexpr double kMaxValue = 9.0;

QCPColorGradient mapGradient() {
  QCPColorGradient g;
  g.clearColorStops();
  const double span = kMaxValue;
  g.setColorStopAt(0.0, QColor(253, 231, 37));         // best stable (yellow)
  g.setColorStopAt(0.5 / span, QColor(33, 145, 140));  // viridis middle
  g.setColorStopAt(1.0 / span, QColor(68, 1, 84));     // worst stable (purple)
  for (int l = 1; l <= 8; ++l) {
    const int gray = kFailShadeGray[static_cast<std::size_t>(l)];
    g.setColorStopAt((l + 0.02) / span, QColor(gray, gray, gray));
    g.setColorStopAt(std::min(1.0, (l + 0.98) / span), QColor(gray, gray, gray));
  }
  g.setLevelCount(1000);
  return g;
}

QCPGraph* marks(QCustomPlot* p, QCPScatterStyle::ScatterShape s, QColor c, double size, const QString& name) {
  QCPGraph* g = p->addGraph();
  g->setLineStyle(QCPGraph::lsNone);
  g->setScatterStyle(QCPScatterStyle(s, QPen(c, 2), Qt::NoBrush, size));
  g->setName(name);
  return g;
}

void addPair(QCPGraph* g, const QualityMap& m, LocationCoord a, LocationCoord b) {
  const int r = m.sampleIndex(a), c = m.sampleIndex(b);
  if (r < 0 || c < 0) return;
  g->addData(c, r);
  g->addData(r, c);
}

}  // namespace

QualityMapPlot::QualityMapPlot(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  plot_ = new QCustomPlot(this);
  plot_->setMinimumSize(200, 200);
  legend_ = new QLabel(this);
  legend_->setWordWrap(true);
  QString leg = tr("Grey = first failed criterion: ");
  for (int l = 1; l <= 7; ++l) {
    const int g = kFailShadeGray[static_cast<std::size_t>(l)];
    leg += QString("<span style='background:rgb(%1,%1,%1);color:white'>&nbsp;%2&nbsp;</span> ")
               .arg(g)
               .arg(name(static_cast<PairLabel>(l)));
  }
  legend_quality_ = leg + tr("· colour: quality of stable pairs (yellow best) · ○ searched grasps, "
                             "<span style='color:#ff2828'>✕</span> search's selection, "
                             "<span style='color:#28c028'>□</span> exhaustive optimum, "
                             "<span style='color:#00b0ff'>+</span> teaching pair");
  legend_->setText(legend_quality_);
  QFont small = legend_->font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  legend_->setFont(small);
  info_->setFont(small);
  // Fixed height: a status text of another line count ("computing..." <-> the summary, on
  // every parameter edit) would resize the plot below it, and a resized QCustomPlot
  // rebuilds its buffers and rescales the colour map: ~20 ms of the GUI thread per edit.
  info_->setFixedHeight(4 * QFontMetrics(small).lineSpacing() + 4);
  info_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  lay->addWidget(info_);
  lay->addWidget(plot_, 1);
  lay->addWidget(legend_);
  cmap_ = new QCPColorMap(plot_->xAxis, plot_->yAxis);
  cmap_->setGradient(mapGradient());
  cmap_->setInterpolate(false);
  cmap_->setDataRange(QCPRange(0, kMaxValue));
  plot_->setPlottingHint(QCP::phFastPolylines, true);
  plot_->xAxis->setLabel(tr("sample of point 2 (contour index / step)"));
  plot_->axisRect()->setupFullAxesBox();
  plot_->yAxis->setLabel(tr("sample of point 1 (upwards)"));
  marks(plot_, QCPScatterStyle::ssCircle, Qt::white, 7, tr("searched grasps"));
  marks(plot_, QCPScatterStyle::ssCross, QColor(255, 40, 40), 12, tr("search's selection"));
  marks(plot_, QCPScatterStyle::ssSquare, QColor(40, 255, 40), 12, tr("exhaustive optimum"));
  // The teaching pair moves while a point is dragged: its own buffered layer, replotted alone.
  marks(plot_, QCPScatterStyle::ssPlus, QColor(0, 200, 255), 14, tr("teaching pair"))->setLayer("overlay");
  plot_->legend->setVisible(false);  // marks explained in the label below (a legend hides the map)
  connect(plot_, &QCustomPlot::mouseRelease, this, [this](QMouseEvent* e) {
    LocationCoord a, b;
    if (pairAt(e->position(), &a, &b)) emit pairClicked(a, b);
  });
  setStatus(tr("no object"));
}

void QualityMapPlot::setStatus(const QString& status) { info_->setText(status); }

bool QualityMapPlot::pairAt(QPointF pos, LocationCoord* p1, LocationCoord* p2) const {
  if (!map_ || map_->samples.empty()) return false;
  const int c = static_cast<int>(std::lround(plot_->xAxis->pixelToCoord(pos.x())));
  const int r = static_cast<int>(std::lround(plot_->yAxis->pixelToCoord(pos.y())));
  const int n = static_cast<int>(map_->samples.size());
  if (r < 0 || c < 0 || r >= n || c >= n || r == c) return false;
  *p1 = map_->samples[static_cast<std::size_t>(r)];
  *p2 = map_->samples[static_cast<std::size_t>(c)];
  return true;
}

QString QualityMapPlot::summary() const {
  if (!map_) return {};
  const QualityMap& m = *map_;
  const Grasp* s = m.search.selectedGrasp();
  QString t = tr("%1 samples (step %2: one every %2 contour points), %3 blocks · exhaustive over %4 pairs: ")
                  .arg(m.samples.size())
                  .arg(m.step)
                  .arg(m.blocks.size())
                  .arg(m.pairs_evaluated);
  t += m.optimum.found ? tr("optimum quality %1").arg(m.optimum.eval.quality, 0, 'f', 4)
                       : tr("no stable pair");
  t += s ? tr(" · search %1 (ratio %2)").arg(s->eval.quality, 0, 'f', 4).arg(m.qualityRatio(), 0, 'f', 4)
         : tr(" · search: no stable grasp");
  t += tr(" · times: exhaustive %1 ms, search %2 ms")
           .arg(m.exhaustive_ms, 0, 'f', 1)
           .arg(m.search_ms, 0, 'f', 2);
  return t;
}

void QualityMapPlot::setMap(std::shared_ptr<const QualityMap> map) {
  map_ = std::move(map);
  success_.reset();  // it belongs to the previous map
  rebuild();
}

void QualityMapPlot::setSuccess(std::shared_ptr<const SuccessMap> success) {
  success_ = std::move(success);
  legend_->setText(success_
                       ? tr("Colour: robust success P(holds) of each pair, %1 seeded samples on a "
                            "%2 x %2 grid (yellow = always holds, purple = never, grey = not computed) "
                            "· ○ searched grasps, <span style='color:#ff2828'>✕</span> search's selection, "
                            "<span style='color:#28c028'>□</span> exhaustive optimum, "
                            "<span style='color:#00b0ff'>+</span> teaching pair")
                             .arg(success_->samples)
                             .arg(success_->probability.rows)
                       : legend_quality_);
  rebuild();
}

double QualityMapPlot::cellValue(int r, int c) const {
  if (!map_) return 0;
  if (success_) {
    const float p = success_->at(r, c);
    return std::isfinite(p) ? 1.0 - p : 8.5;
  }
  const int l = map_->label(r, c);
  return l == 0 ? (map_->quality(r, c) - lo_) / std::max(1e-12, hi_ - lo_) : l + 0.5;
}

void QualityMapPlot::setCurrentPair(LocationCoord p1, LocationCoord p2) {
  cur1_ = p1;
  cur2_ = p2;
  QCPGraph* g = plot_->graph(3);
  g->data()->clear();
  if (map_) addPair(g, *map_, p1, p2);
  plot_->layer("overlay")->replot();
}

void QualityMapPlot::rebuild() {
  for (int i = 0; i < plot_->graphCount(); ++i) plot_->graph(i)->data()->clear();
  plot_->clearItems();
  const int n = map_ ? static_cast<int>(map_->samples.size()) : 0;
  cmap_->data()->setSize(std::max(1, n), std::max(1, n));
  cmap_->data()->setRange(QCPRange(0, std::max(1, n - 1)), QCPRange(0, std::max(1, n - 1)));
  if (n == 0) {
    cmap_->data()->fill(0);
    plot_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const QualityMap& m = *map_;
  lo_ = 1e300, hi_ = -1e300;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      if (m.label(r, c) == 0)
        lo_ = std::min(lo_, double(m.quality(r, c))), hi_ = std::max(hi_, double(m.quality(r, c)));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) cmap_->data()->setCell(c, r, cellValue(r, c));
  for (const QualityMapBlock& b : m.blocks)
    if (b.first_sample > 0)
      for (bool vertical : {true, false}) {
        auto* line = new QCPItemStraightLine(plot_);
        line->setPen(QPen(Qt::white, 1));
        const double x = b.first_sample - 0.5;
        line->point1->setCoords(vertical ? x : 0, vertical ? 0 : x);
        line->point2->setCoords(vertical ? x : 1, vertical ? 1 : x);
      }
  for (const Grasp& g : m.search.grasps) addPair(plot_->graph(0), m, g.p1_loc, g.p2_loc);
  if (const Grasp* s = m.search.selectedGrasp()) addPair(plot_->graph(1), m, s->p1_loc, s->p2_loc);
  if (m.optimum.found) addPair(plot_->graph(2), m, m.optimum.p1, m.optimum.p2);
  addPair(plot_->graph(3), m, cur1_, cur2_);
  plot_->xAxis->setRange(-0.5, n - 0.5);
  plot_->yAxis->setRange(-0.5, n - 0.5);
  setStatus(summary());
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

}  // namespace gw::widgets
