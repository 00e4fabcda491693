#include "widgets/curvature_plot.hpp"

#include <qcustomplot.h>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <limits>

#include "widgets/plot_export.hpp"

namespace gw::widgets {

CurvaturePlot::CurvaturePlot(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Contour:"), this));
  contour_box_ = new QComboBox(this);
  contour_box_->setObjectName("contourBox");
  top->addWidget(contour_box_);
  info_ = new QLabel(this);
  info_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // never widens the window
  top->addWidget(info_, 1);
  layout->addLayout(top);
  plot_ = new QCustomPlot(this);
  plot_->setNoAntialiasingOnDrag(true);
  plot_->setPlottingHint(QCP::phFastPolylines, true);  // one drawPolyline, not one line per segment
  plot_->xAxis->setLabel(tr("contour point index"));
  plot_->yAxis->setLabel(tr("curvature alpha (deg, 180 = flat)"));
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->axisRect()->setRangeZoom(Qt::Horizontal);
  plot_->axisRect()->setRangeDrag(Qt::Horizontal);
  plot_->setMinimumHeight(140);
  layout->addWidget(plot_, 1);
  addPlotExportMenu(plot_, "curvature");
  connect(contour_box_, &QComboBox::activated, this, [this](int i) {
    contour_ = i;
    rebuild();
  });
  connect(plot_, &QCustomPlot::mousePress, this, [this](QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || plot_->graphCount() == 0) return;
    const double x = plot_->xAxis->pixelToCoord(e->position().x());
    const int idx = static_cast<int>(std::lround(x));
    if (idx >= 0 && idx < pointCount()) emit pointClicked(contour_, idx);
  });
}

int CurvaturePlot::pointCount() const { return plot_->graphCount() ? plot_->graph(0)->dataCount() : 0; }

namespace {
/// What rebuild() shows of a search: curvature, regions, the selected grasp's points.
bool samePlot(const GraspSearchResult& a, int sel_a, const GraspSearchResult& b, int sel_b) {
  if (a.curvature_deg != b.curvature_deg || a.regions.size() != b.regions.size()) return false;
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    const GraspRegion &ra = a.regions[i], &rb = b.regions[i];
    if (ra.contour != rb.contour || ra.first != rb.first || ra.last != rb.last) return false;
  }
  const int ia = sel_a >= 0 ? sel_a : a.selected, ib = sel_b >= 0 ? sel_b : b.selected;
  const bool va = ia >= 0 && ia < static_cast<int>(a.grasps.size()),
             vb = ib >= 0 && ib < static_cast<int>(b.grasps.size());
  if (va != vb) return false;
  if (!va) return true;
  const Grasp &ga = a.grasps[static_cast<std::size_t>(ia)], &gb = b.grasps[static_cast<std::size_t>(ib)];
  return ga.p1_loc == gb.p1_loc && ga.p2_loc == gb.p2_loc;
}
}  // namespace

void CurvaturePlot::setFrame(std::shared_ptr<const FrameResult> f, double alpha_deg, int selected_grasp) {
  // While tracking, the search result is a copy of the last search: same plot, no replot.
  const bool same = frame_ && f && alpha_deg == alpha_deg_ &&
                    samePlot(frame_->left_search, selected_, f->left_search, selected_grasp);
  frame_ = std::move(f);
  alpha_deg_ = alpha_deg;
  selected_ = selected_grasp;
  if (!same) rebuild();
}

void CurvaturePlot::setHighlight(int contour, int index) {
  hl_contour_ = contour;
  hl_index_ = index;
  if (contour >= 0 && contour != contour_ && contour < contour_box_->count()) {
    contour_ = contour;
    rebuild();
    return;
  }
  if (tracer_) {
    const bool on = contour == contour_ && index >= 0 && index < pointCount();
    tracer_->setVisible(on);
    if (on) tracer_->setGraphKey(index);
    plot_->replot(QCustomPlot::rpQueuedReplot);
  }
}

void CurvaturePlot::updateContourBox(const GraspSearchResult* gs) {
  const int n_contours = gs ? static_cast<int>(gs->curvature_deg.size()) : 0;
  if (contour_box_->count() != n_contours) {
    contour_box_->clear();
    const ObjectDescription* obj = frame_ ? frame_->left_perception.selectedObject() : nullptr;
    for (int c = 0; c < n_contours; ++c) {
      const bool ext = obj && c < static_cast<int>(obj->contours.size())
                           ? obj->contours[static_cast<std::size_t>(c)].external
                           : c == 0;
      contour_box_->addItem(ext ? tr("%1 (external)").arg(c) : tr("%1 (hole)").arg(c));
    }
  }
  if (contour_ >= n_contours) contour_ = 0;
  contour_box_->setCurrentIndex(contour_);
}

void CurvaturePlot::addRegionShading(const GraspSearchResult& gs, int n) {
  // Grasp regions shaded (may wrap around the end of the contour): one filled graph of
  // flat segments separated by NaN gaps, drawn on the background layer — one item to
  // draw instead of one translucent rectangle per region (measured: 17 regions cost ~4.6 ms
  // per replot as rectangles).
  QVector<double> shade_x, shade_y;
  auto shade = [&](double a, double b) {
    shade_x << a - 0.5 << b + 0.5 << b + 0.5;
    shade_y << 185 << 185 << std::numeric_limits<double>::quiet_NaN();
  };
  for (const GraspRegion& r : gs.regions) {
    if (r.contour != contour_) continue;
    if (r.last >= r.first)
      shade(r.first, r.last);
    else {
      shade(r.first, n - 1);
      shade(0, r.last);
    }
  }
  QCPGraph* regions_graph = plot_->addGraph();  // graph(0) stays the curvature
  regions_graph->setName(tr("grasp regions"));
  regions_graph->setLayer("background");
  regions_graph->setPen(Qt::NoPen);
  regions_graph->setBrush(QColor(255, 215, 0, 70));
  regions_graph->setAntialiasedFill(false);
  regions_graph->setData(shade_x, shade_y, true);
}

void CurvaturePlot::addSelectionAndTracer(const GraspSearchResult& gs, QCPGraph* curve, int n) {
  // The selected grasp's contact points on this contour.
  const int sel = selected_ >= 0 ? selected_ : gs.selected;
  if (sel >= 0 && sel < static_cast<int>(gs.grasps.size())) {
    const Grasp& gr = gs.grasps[static_cast<std::size_t>(sel)];
    for (const LocationCoord& l : {gr.p1_loc, gr.p2_loc}) {
      if (l.contour != contour_) continue;
      auto* v = new QCPItemStraightLine(plot_);
      v->point1->setCoords(l.point, 0);
      v->point2->setCoords(l.point, 1);
      v->setPen(QPen(QColor(230, 40, 40), 1.5));
    }
  }
  tracer_ = new QCPItemTracer(plot_);
  tracer_->setGraph(curve);
  tracer_->setStyle(QCPItemTracer::tsCircle);
  tracer_->setSize(9);
  tracer_->setPen(QPen(QColor(255, 0, 255), 2));
  tracer_->setVisible(false);
  if (hl_contour_ == contour_ && hl_index_ >= 0 && hl_index_ < n) {
    tracer_->setGraphKey(hl_index_);
    tracer_->setVisible(true);
  }
}

void CurvaturePlot::rebuild() {
  plot_->clearGraphs();
  plot_->clearItems();
  tracer_ = nullptr;
  const GraspSearchResult* gs = frame_ ? &frame_->left_search : nullptr;
  updateContourBox(gs);
  if (!gs || gs->curvature_deg.empty()) {
    info_->setText(tr("no grasp search"));
    plot_->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  const auto& curv = gs->curvature_deg[static_cast<std::size_t>(contour_)];
  const int n = static_cast<int>(curv.size());
  QVector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) {
    x[i] = i;
    y[i] = curv[static_cast<std::size_t>(i)];
  }
  double ymin = 180;
  for (double v : y) ymin = std::min(ymin, v);
  ymin = std::max(0.0, std::floor((std::min(ymin, alpha_deg_) - 10) / 10) * 10);
  plot_->xAxis->setRange(0, std::max(1, n - 1));
  plot_->yAxis->setRange(ymin, 185);

  QCPGraph* g = plot_->addGraph();
  g->setData(x, y, true);
  g->setPen(QPen(QColor(20, 90, 200), 1.0));  // 1.5 px doubled the replot time (raster stroker)
  g->setAntialiased(false);  // ~1000 one-pixel steps: antialiased strokes were most of the replot
  g->setName(tr("alpha_i"));
  addRegionShading(*gs, n);

  auto* thr = new QCPItemStraightLine(plot_);
  thr->point1->setCoords(0, alpha_deg_);
  thr->point2->setCoords(1, alpha_deg_);
  thr->setPen(QPen(QColor(200, 0, 0), 1.2, Qt::DashLine));
  int regions = 0;
  for (const GraspRegion& r : gs->regions) regions += r.contour == contour_;
  info_->setText(tr("<span style='color:#c00000'>- - α = %1°</span> · %2 grasp regions (shaded) · "
                    "<span style='color:#e02828'>| selected grasp points</span>")
                     .arg(alpha_deg_, 0, 'f', 1)
                     .arg(regions));
  addSelectionAndTracer(*gs, g, n);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

nlohmann::json CurvaturePlot::saveState() const { return {{"contour", contour_}}; }
void CurvaturePlot::restoreState(const nlohmann::json& j) {
  if (j.is_object() && j.contains("contour") && j["contour"].is_number_integer())
    contour_ = j["contour"].get<int>();
  rebuild();
}

}  // namespace gw::widgets
