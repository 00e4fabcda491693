#include "teaching_docks.hpp"
#include "dock_ids.hpp"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QThread>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

#include "execution_request.hpp"
#include "teaching_model.hpp"
#include "widgets/execution_overlays.hpp"
#include "widgets/image_convert.hpp"
#include "widgets/teaching_overlays.hpp"
#include "widgets/teaching_view.hpp"

namespace gw::app {
namespace {

/// The sliders: parameter, label, slider steps per unit.
struct SliderDef {
  const char* parameter;
  const char* label;
  double scale;
};

constexpr SliderDef kSliders[] = {
    {"alpha_deg", "α (curvature, deg)", 1},    {"beta_deg", "β (friction cone, deg)", 2},
    {"gamma_px", "γ (to centroid, px)", 1},    {"finger_width_px", "finger width (px)", 2},
    {"min_opening_px", "min opening (px)", 1}, {"max_opening_px", "max opening (px)", 1}};

/// Slider upper bounds kept usable (the parameters allow far larger values).
double sliderMax(const char* p, double spec_max) {
  const std::string n = p;
  if (n == "max_opening_px" || n == "min_opening_px") return std::min(spec_max, 1000.0);
  if (n == "gamma_px") return std::min(spec_max, 200.0);
  if (n == "finger_width_px") return std::min(spec_max, 60.0);
  return spec_max;
}

}  // namespace

TeachingDock::TeachingDock(QWidget* parent) : SessionDock(tr("Teaching mode"), dock_id::kTeaching, parent) {
  auto* w = new QWidget(this);
  auto* lay = new QVBoxLayout(w);
  lay->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QHBoxLayout;
  source_ = new QLabel(w);
  draw_ = new QToolButton(w);
  draw_->setText(tr("Draw polygon"));
  draw_->setCheckable(true);
  draw_->setToolTip(tr("Click the vertices of a shape, double click to close it"));
  auto* frame_obj = new QToolButton(w);
  frame_obj->setText(tr("Frame object"));
  frame_obj->setToolTip(tr("Teach on the selected object of the shown frame again"));
  bar->addWidget(source_, 1);
  bar->addWidget(draw_);
  bar->addWidget(frame_obj);
  lay->addLayout(bar);
  // The view and the verdict side by side, the sliders below both: in a 500 px dock
  // (1366 x 768 screen) the two slider columns fit under the pair, not beside the verdict.
  split_ = new QSplitter(Qt::Horizontal, w);
  view_ = new widgets::TeachingView(split_);
  // Painted, not a rich-text document: laying a criteria table out again on every edit was
  // ~1/5 of the GUI thread's time in benchmark-param-change (widgets/verdict_view.hpp).
  verdict_ = new widgets::VerdictView(split_);
  verdict_->setObjectName("teachingVerdict");
  split_->addWidget(view_);
  split_->addWidget(verdict_);
  split_->setStretchFactor(0, 1);
  split_->setStretchFactor(1, 1);
  split_->setChildrenCollapsible(false);  // a narrow dock shrinks the view, never hides the verdict
  verdict_->setMinimumWidth(235);         // the criteria table
  lay->addWidget(split_, 1);
  auto* sliders = new QWidget(w);
  buildSliders(sliders);
  lay->addWidget(sliders);
  setWidget(w);

  connect(draw_, &QToolButton::toggled, this, [this](bool on) {
    view_->setDrawMode(on);
    draft_.clear();
    updateVerdict();
  });
  connect(frame_obj, &QToolButton::clicked, this, [this] {
    draw_->setChecked(false);
    if (session_) session_->teaching()->clearPolygon();
  });
  connect(view_, &widgets::TeachingView::vertexAdded, this, [this](QPointF p) {
    draft_.push_back(p);
    updateVerdict();
  });
  connect(view_, &widgets::TeachingView::polygonFinished, this, [this] {
    std::vector<cv::Point2d> poly;
    for (const QPointF& p : draft_) poly.emplace_back(p.x(), p.y());
    draft_.clear();
    draw_->setChecked(false);
    if (session_ && poly.size() >= 3) session_->teaching()->setPolygon(poly);
  });
  connect(view_, &widgets::TeachingView::pointDragged, this, [this](int h, QPointF p) {
    if (!session_) return;
    const auto obj = session_->teaching()->object();
    if (!obj) return;
    const LocationCoord l = nearestContourPoint(*obj, {p.x(), p.y()});
    if (l.contour >= 0) session_->teaching()->setPoint(h, l);
  });
}

void TeachingDock::buildSliders(QWidget* box) {
  auto* grid = new QGridLayout(box);  // two columns of (label, slider, value)
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setVerticalSpacing(1);
  int index = 0;
  for (const SliderDef& d : kSliders) {
    auto* row = new QWidget(box);
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto* s = new QSlider(Qt::Horizontal, row);
    s->setMinimumWidth(70);  // never squeezed to a dot in a narrow dock (1366x768)
    auto* v = new QLabel(row);
    v->setMinimumWidth(44);
    h->addWidget(s, 1);
    h->addWidget(v);
    s->setObjectName(QString("slider_%1").arg(d.parameter));
    auto* label = new QLabel(tr(d.label), box);
    grid->addWidget(label, index / 2, (index % 2) * 2);
    grid->addWidget(row, index / 2, (index % 2) * 2 + 1);
    ++index;
    sliders_[d.parameter] = s;
    slider_values_[d.parameter] = v;
    const QString name = d.parameter;
    const double scale = d.scale;
    connect(s, &QSlider::valueChanged, this, [this, name, scale](int pos) {
      if (!session_) return;
      const double value = pos / scale;
      slider_values_[name]->setText(QString::number(value));
      if (std::abs(session_->parameters().getDouble(name.toStdString()) - value) > 1e-9)
        session_->editParameter(name, value);
    });
  }
}

QSlider* TeachingDock::slider(const QString& parameter) const {
  auto it = sliders_.find(parameter);
  return it == sliders_.end() ? nullptr : it->second;
}

void TeachingDock::syncSliders() {
  for (const SliderDef& d : kSliders) {
    QSlider* s = sliders_[d.parameter];
    const ParamSpec& spec = session_->parameters().spec(d.parameter);
    const double v = session_->parameters().getDouble(d.parameter);
    const QSignalBlocker block(s);
    s->setRange(static_cast<int>(std::ceil(spec.min * d.scale)),
                static_cast<int>(std::floor(sliderMax(d.parameter, spec.max) * d.scale)));
    s->setValue(static_cast<int>(std::lround(v * d.scale)));
    s->setToolTip(QString("%1: %2").arg(d.parameter, QString::fromStdString(spec.description)));
    slider_values_[d.parameter]->setText(QString::number(v));
  }
}

void TeachingDock::setSession(Session* s) {
  session_ = s;
  TeachingModel* m = s->teaching();
  connect(m, &TeachingModel::objectChanged, this, [this] { onImageChanged(); });
  connect(m, &TeachingModel::pointsChanged, this, [this] { updateVerdict(); });
  connect(s, &Session::parametersChanged, this, [this] {
    syncSliders();
    updateVerdict();
  });
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) {
    if (v) queueRefresh([this] { onImageChanged(); });
  });
  s->registerPanelState(
      "teaching_dock",
      [this] {
        return nlohmann::json{{"split", {split_->sizes().value(0), split_->sizes().value(1)}},
                              {"layers",
                               {{"teach_neighbourhood", view_->layerVisible("teach_neighbourhood")},
                                {"teach_normals", view_->layerVisible("teach_normals")},
                                {"teach_line", view_->layerVisible("teach_line")}}}};
      },
      [this](const nlohmann::json& j) {
        if (!j.is_object()) return;
        if (j.contains("split") && j["split"].is_array() && j["split"].size() == 2 &&
            j["split"][0].is_number_integer() && j["split"][1].is_number_integer())
          split_->setSizes({j["split"][0].get<int>(), j["split"][1].get<int>()});
        if (j.contains("layers") && j["layers"].is_object())
          for (const auto& [k, v] : j["layers"].items())
            if (v.is_boolean()) view_->setLayerVisible(QString::fromStdString(k), v.get<bool>());
        updateVerdict();
      });
  syncSliders();
  onImageChanged();
}

void TeachingDock::onImageChanged() {
  if (!session_) return;
  TeachingModel* m = session_->teaching();
  // A re-run of the same frame keeps its image: convert it only when it changed.
  if (m->image().data != shown_image_.data || m->image().size() != shown_image_.size() ||
      view_->image().isNull()) {
    shown_image_ = m->image();
    view_->setImage(widgets::toQImage(shown_image_));
    if (const auto obj = m->object(); obj && !obj->empty()) {
      QRectF b;
      for (const cv::Point2d& p : obj->external().points) b = b.united(QRectF(p.x, p.y, 1, 1));
      view_->focusOn(b);
    }
  }
  source_->setText(m->objectSource());
  updateVerdict();
}

void TeachingDock::setVerdict(widgets::Verdict v) { verdict_->setVerdict(std::move(v)); }

void TeachingDock::setVerdictMessage(const QString& text) {
  widgets::Verdict v;
  v.lines.push_back({text, QColor(), false});
  setVerdict(std::move(v));
}

void TeachingDock::updateVerdict() {
  if (!session_) return;
  QElapsedTimer t;
  t.start();
  TeachingModel* m = session_->teaching();
  const auto obj = m->object();
  std::vector<widgets::OverlayLayer> layers;
  inspection_.reset();
  if (obj && m->pointsValid() && !(m->point(0) == m->point(1))) {
    GraspParams prm;
    try {
      prm = GraspParams::fromParameters(session_->parameters());
    } catch (const std::exception&) {
    }
    inspection_ = inspectPair(*obj, m->point(0), m->point(1), prm);
    layers = widgets::teachingLayers(*obj, *inspection_);
    widgets::Verdict v = widgets::verdictOf(*inspection_, prm);
    // Would it hold? The simulator closes the jaws on this pair (execution/execution.hpp).
    widgets::appendWouldItHold(
        v, simulatePair(*obj, inspection_->p1.p_px, inspection_->p2.p_px, session_->parameters()));
    setVerdict(std::move(v));
    view_->setHandles(QPointF(inspection_->p1.p_px.x, inspection_->p1.p_px.y),
                      QPointF(inspection_->p2.p_px.x, inspection_->p2.p_px.y), true);
  } else {
    setVerdictMessage(
        obj ? tr("Place two different grasp points (drag the handles, or click the quality map).")
            : tr("No object: open a scene or an image, or draw a polygon."));
    view_->setHandles({}, {}, false);
  }
  if (!draft_.empty()) layers.push_back(widgets::polygonDraftLayer(draft_));
  view_->setLayers(std::move(layers));
  last_update_ms_ = t.nsecsElapsed() / 1e6;
}

}  // namespace gw::app
