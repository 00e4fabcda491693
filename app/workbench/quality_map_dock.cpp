// The Quality map dock: the quality map of the teaching object (grasp/quality_map.hpp),
// or its pairs coloured by robust success (evaluation/success_map.hpp), computed on a
// worker thread so the GUI thread never waits for it.
#include <QComboBox>
#include <QHBoxLayout>
#include <QSpinBox>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include "dock_ids.hpp"
#include "evaluation/success_map.hpp"
#include "teaching_docks.hpp"
#include "teaching_model.hpp"
#include "widgets/quality_map_plot.hpp"

namespace gw::app {
namespace {
constexpr int kQualityMapDebounceMs = 120;
}  // namespace

// ------------------------------------------------------------------ quality map

QualityMapDock::QualityMapDock(QWidget* parent)
    : SessionDock(tr("Quality map"), dock_id::kQualityMap, parent) {
  auto* w = new QWidget(this);
  auto* lay = new QVBoxLayout(w);
  lay->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QHBoxLayout;
  samples_ = new QSpinBox(w);
  samples_->setRange(20, 1000);
  samples_->setValue(300);
  samples_->setSuffix(tr(" samples max"));
  samples_->setToolTip(tr("Rows (= columns) of the map at most; the subsampling step follows"));
  colour_ = new QComboBox(w);
  colour_->setObjectName("qualityMapColour");
  colour_->addItem(tr("colour: quality"));
  colour_->addItem(tr("colour: success probability"));
  colour_->setToolTip(tr("Success probability: the robust success of each pair (the Execution view's "
                         "simulator, seeded perturbations), on a grid of at most %1 rows")
                          .arg(SuccessMapOptions{}.max_rows));
  bar->addWidget(colour_);
  bar->addStretch(1);
  bar->addWidget(samples_);
  lay->addLayout(bar);
  plot_ = new widgets::QualityMapPlot(w);
  lay->addWidget(plot_, 1);
  setWidget(w);
  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(kQualityMapDebounceMs);
  connect(debounce_, &QTimer::timeout, this, [this] {
    if (!worker_ && dirty_) start();
  });
  connect(samples_, &QSpinBox::valueChanged, this, [this] { request(); });
  connect(colour_, &QComboBox::currentIndexChanged, this, [this] { request(); });
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) {
    if (v && stale_) queueRefresh([this] { request(); });
  });
}

QualityMapDock::~QualityMapDock() {
  if (worker_) worker_->wait();
}

void QualityMapDock::setSession(Session* s) {
  session_ = s;
  TeachingModel* m = s->teaching();
  connect(m, &TeachingModel::objectChanged, this, [this] { request(); });
  connect(s, &Session::parametersChanged, this, [this] { request(); });
  connect(m, &TeachingModel::pointsChanged, this,
          [this, m] { plot_->setCurrentPair(m->point(0), m->point(1)); });
  connect(plot_, &widgets::QualityMapPlot::pairClicked, this,
          [this](LocationCoord a, LocationCoord b) { session_->teaching()->setPoints(a, b); });
  s->registerPanelState(
      "quality_map",
      [this] {
        return nlohmann::json{{"max_samples", samples_->value()}, {"colour_by_success", colourBySuccess()}};
      },
      [this](const nlohmann::json& j) {
        if (j.is_object() && j.contains("max_samples") && j["max_samples"].is_number_integer())
          samples_->setValue(j["max_samples"].get<int>());
        if (j.is_object() && j.contains("colour_by_success") && j["colour_by_success"].is_boolean())
          setColourBySuccess(j["colour_by_success"].get<bool>());
      });
  request();
}

void QualityMapDock::request() {
  if (!session_) return;
  stale_ = !shownToUser() && window()->isVisible();
  if (stale_) return;
  dirty_ = true;
  debounce_->start();  // a burst of edits (a slider dragged) costs one map
}

void QualityMapDock::start() {
  dirty_ = false;
  const auto obj = session_->teaching()->object();
  if (!obj) {
    plot_->setMap(nullptr);
    plot_->setStatus(tr("no object"));
    emit mapReady();
    return;
  }
  GraspParams prm;
  try {
    prm = GraspParams::fromParameters(session_->parameters());
  } catch (const std::exception&) {
  }
  QualityMapOptions opt;
  opt.max_samples = samples_->value();
  ExecutionParams exec;
  try {
    exec = ExecutionParams::fromParameters(session_->parameters());
  } catch (const std::exception&) {
  }
  const bool success = colourBySuccess();
  plot_->setStatus((success ? tr("computing the map and the success of its pairs, %1 contour points...")
                            : tr("computing the map of %1 contour points..."))
                       .arg(obj->contours.front().points.size()));
  QualityMapDock* self =
      this;  // the destructor waits for the thread; a queued call to a deleted dock is dropped
  worker_ = QThread::create([self, obj, prm, opt, exec, success] {
    auto map = std::make_shared<const QualityMap>(computeQualityMap(*obj, prm, opt));
    std::shared_ptr<const SuccessMap> sm;
    if (success) sm = std::make_shared<const SuccessMap>(computeSuccessMap(*map, *obj, prm, exec));
    QMetaObject::invokeMethod(
        self,
        [self, map, sm] {
          self->plot_->setMap(map);
          if (sm) self->plot_->setSuccess(sm);
          TeachingModel* m = self->session_->teaching();
          self->plot_->setCurrentPair(m->point(0), m->point(1));
          if (!self->dirty_) emit self->mapReady();
        },
        Qt::QueuedConnection);
  });
  connect(worker_, &QThread::finished, this, [this] {
    worker_->deleteLater();
    worker_ = nullptr;
    if (dirty_) debounce_->start();
  });
  worker_->start(QThread::LowPriority);
}

bool QualityMapDock::colourBySuccess() const { return colour_->currentIndex() == 1; }
void QualityMapDock::setColourBySuccess(bool on) { colour_->setCurrentIndex(on ? 1 : 0); }

}  // namespace gw::app
