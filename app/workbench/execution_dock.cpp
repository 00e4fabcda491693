#include "execution_dock.hpp"
#include "dock_ids.hpp"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>
#include <limits>

#include "common/install_layout.hpp"
#include "robust_success_job.hpp"
#include "widgets/execution_overlays.hpp"
#include "widgets/image_convert.hpp"
#include "widgets/teaching_view.hpp"
#include "widgets/verdict_view.hpp"

namespace gw::app {
namespace {

constexpr int kAnimationTickMs = 30;
constexpr int kAnimationTicks = 70;  ///< Close plays the trace in about 2 s
constexpr const char* kLayerIds[] = {"exec_start", "exec_path", "exec_object", "exec_jaws", "exec_contacts"};

/// The image px box shown: centred on the grasp, holding the jaws' pre-grasp extent and at
/// least half the object's box (the object's turn near the jaws stays readable; wheel and
/// double click zoom out).
QRectF sceneBox(const ExecutionObject& obj, const ExecutionGrasp& g) {
  QRectF b;
  for (const auto& c : obj.contours)
    for (const cv::Point2d& p : c) b = b.united(QRectF(p.x, p.y, 1, 1));
  const double half = std::max({g.opening_px / 2 + 20, b.width() / 4, b.height() / 4});
  return QRectF(g.center_px.x - half, g.center_px.y - half, 2 * half, 2 * half);
}

}  // namespace

ExecutionDock::ExecutionDock(QWidget* parent) : SessionDock(tr("Execution"), dock_id::kExecution, parent) {
  auto* w = new QWidget(this);
  auto* lay = new QVBoxLayout(w);
  lay->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QHBoxLayout;
  what_ = new QLabel(w);
  what_->setWordWrap(true);
  close_ = new QPushButton(tr("Close"), w);
  close_->setObjectName("executionClose");
  close_->setToolTip(tr("Close the jaws: play the simulated closing from the pre-grasp opening"));
  bar->addWidget(what_, 1);
  bar->addWidget(close_);
  lay->addLayout(bar);
  split_ = new QSplitter(Qt::Horizontal, w);
  view_ = new widgets::TeachingView(split_);
  verdict_ = new widgets::VerdictView(split_);
  verdict_->setObjectName("executionVerdict");
  verdict_->setMinimumWidth(235);
  split_->addWidget(view_);
  split_->addWidget(verdict_);
  split_->setStretchFactor(0, 3);
  split_->setStretchFactor(1, 2);
  split_->setChildrenCollapsible(false);
  lay->addWidget(split_, 1);
  auto* time = new QHBoxLayout;
  slider_ = new QSlider(Qt::Horizontal, w);
  slider_->setObjectName("executionTime");
  slider_->setToolTip(tr("Time: scrub the closing, from the pre-grasp opening to the end"));
  step_label_ = new QLabel(w);
  step_label_->setMinimumWidth(190);
  time->addWidget(new QLabel(tr("time"), w));
  time->addWidget(slider_, 1);
  time->addWidget(step_label_);
  lay->addLayout(time);
  lay->addWidget(buildSettings(w));
  setWidget(w);
  anim_ = new QTimer(this);
  anim_->setInterval(kAnimationTickMs);
  job_ = new RobustSuccessJob(this);
  connect(anim_, &QTimer::timeout, this, &ExecutionDock::animate);
  connect(close_, &QPushButton::clicked, this, [this] {
    slider_->setValue(0);
    anim_->start();
  });
  connect(slider_, &QSlider::valueChanged, this, [this] { redraw(); });
  connect(job_, &BackgroundJob::finished, this, [this] {
    updateVerdict();
    if (job_->result() && job_->resultKey() == key_) emit robustReady();
  });
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool v) {
    if (v && stale_) queueRefresh([this] { refresh(); });
  });
}

ExecutionDock::~ExecutionDock() = default;

QWidget* ExecutionDock::buildSettings(QWidget* parent) {
  auto* box = new QWidget(parent);
  auto* h = new QHBoxLayout(box);
  h->setContentsMargins(0, 0, 0, 0);
  mu_ = new QDoubleSpinBox(box);
  mu_->setObjectName("executionMu");
  mu_->setRange(-1, 10);
  mu_->setDecimals(3);
  mu_->setSingleStep(0.05);
  mu_->setSpecialValueText(tr("tan β"));
  mu_->setToolTip(tr("Pad friction coefficient μ (Coulomb); tan β: β's friction cone (thesis 5.2.6)"));
  samples_ = new QSpinBox(box);
  samples_->setObjectName("executionSamples");
  samples_->setRange(0, 100000);
  samples_->setSpecialValueText(tr("off"));
  samples_->setToolTip(tr("Robust success: seeded perturbed simulations (0: not computed)"));
  seed_ = new QSpinBox(box);
  seed_->setObjectName("executionSeed");
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setToolTip(tr("Robust success: std::mt19937_64 seed (same seed, same probability)"));
  gripper_ = new QToolButton(box);
  gripper_->setText(tr("Gripper profile…"));
  gripper_->setToolTip(
      tr("Load a gripper profile (JSON, px or mm: samples/grippers) into the grasp "
         "parameters' gripper fields"));
  px_per_mm_ = new QDoubleSpinBox(box);
  px_per_mm_->setObjectName("executionPxPerMm");
  px_per_mm_->setRange(0.01, 1000);
  px_per_mm_->setValue(1.0);
  px_per_mm_->setSuffix(tr(" px/mm"));
  px_per_mm_->setToolTip(
      tr("Scale used to load a mm profile: focal_px / depth_mm at the object (thesis 4.1)"));
  gripper_label_ = new QLabel(box);
  h->addWidget(new QLabel(tr("μ"), box));
  h->addWidget(mu_);
  h->addWidget(new QLabel(tr("samples"), box));
  h->addWidget(samples_);
  h->addWidget(new QLabel(tr("seed"), box));
  h->addWidget(seed_);
  h->addWidget(gripper_);
  h->addWidget(px_per_mm_);
  h->addWidget(gripper_label_, 1);
  return box;
}

void ExecutionDock::connectSettings() {
  auto edit = [this](const char* name, ParamValue v) {
    if (session_ && session_->parameters().has(name) && !(session_->parameters().value(name) == v))
      session_->editParameter(name, v);
  };
  connect(mu_, &QDoubleSpinBox::valueChanged, this, [edit](double v) { edit(kFrictionParam, v); });
  connect(samples_, &QSpinBox::valueChanged, this, [edit](int v) { edit(kSamplesParam, std::int64_t{v}); });
  connect(seed_, &QSpinBox::valueChanged, this, [edit](int v) { edit(kSeedParam, std::int64_t{v}); });
  connect(gripper_, &QToolButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Gripper profile"),
                                                      QString::fromStdString(gw::samplesDir()) + "/grippers",
                                                      tr("Gripper profiles (*.json)"));
    if (!path.isEmpty()) loadGripperProfile(path);
  });
}

void ExecutionDock::syncSettings() {
  const ParameterSet& p = session_->parameters();
  const ExecutionParams e = ExecutionParams::fromParameters(p);
  {
    const QSignalBlocker b1(mu_), b2(samples_), b3(seed_);
    mu_->setValue(e.mu < 0 ? -1 : e.mu);
    samples_->setValue(e.samples);
    seed_->setValue(static_cast<int>(std::min<std::int64_t>(e.seed, std::numeric_limits<int>::max())));
  }
  GraspParams g;
  try {
    g = GraspParams::fromParameters(p);
  } catch (const std::exception&) {
  }
  gripper_label_->setText(tr("stroke [%1, %2] px · jaw %3 px · clearance %4 px")
                              .arg(g.min_opening_px)
                              .arg(g.max_opening_px)
                              .arg(g.finger_width_px)
                              .arg(g.clearance_px));
}

bool ExecutionDock::loadGripperProfile(const QString& path) {
  if (!session_) return false;
  try {
    const GripperProfile profile = gw::loadGripperProfile(path.toStdString());
    GraspParams g = GraspParams::fromParameters(session_->parameters());
    applyGripper(profile, g, px_per_mm_->value());
    const nlohmann::json values = {{"min_opening_px", g.min_opening_px},
                                   {"max_opening_px", g.max_opening_px},
                                   {"finger_width_px", g.finger_width_px},
                                   {"clearance_px", g.clearance_px}};
    gripper_label_->setToolTip(QString::fromStdString(profile.name));
    return session_->editParameters(
        values,
        tr("Gripper profile %1 (%2)").arg(QString::fromStdString(profile.name), QFileInfo(path).fileName()));
  } catch (const std::exception& e) {
    session_->log(LogLevel::Error, QString::fromStdString(e.what()));
    return false;
  }
}

void ExecutionDock::setSession(Session* s) {
  session_ = s;
  auto queue = [this] { queueRefresh([this] { refresh(); }); };
  connect(s->playback(), &PlaybackController::frameChanged, this, queue);
  connect(s, &Session::selectedGraspChanged, this, queue);
  connect(s, &Session::parametersChanged, this, [this, queue] {
    syncSettings();
    queue();
  });
  connectSettings();
  s->registerPanelState(
      "execution_dock",
      [this] {
        nlohmann::json layers = nlohmann::json::object();
        for (const char* id : kLayerIds) layers[id] = view_->layerVisible(id);
        return nlohmann::json{{"split", {split_->sizes().value(0), split_->sizes().value(1)}},
                              {"step", slider_->value()},
                              {"layers", layers}};
      },
      [this](const nlohmann::json& j) {
        if (!j.is_object()) return;
        if (j.contains("split") && j["split"].is_array() && j["split"].size() == 2 &&
            j["split"][0].is_number_integer() && j["split"][1].is_number_integer())
          split_->setSizes({j["split"][0].get<int>(), j["split"][1].get<int>()});
        if (j.contains("layers") && j["layers"].is_object())
          for (const auto& [k, v] : j["layers"].items())
            if (v.is_boolean()) view_->setLayerVisible(QString::fromStdString(k), v.get<bool>());
        if (j.contains("step") && j["step"].is_number_integer()) slider_->setValue(j["step"].get<int>());
        redraw();
      });
  syncSettings();
  refresh();
}

quint64 ExecutionDock::inputKey() const {
  if (!request_) return 0;
  const ExecutionRequest& r = *request_;
  ParameterSet p;
  p.add(ExecutionParams::specs());
  r.exec.toParameters(p);
  const nlohmann::json j = {reinterpret_cast<std::uintptr_t>(r.object),
                            r.grasp.center_px.x,
                            r.grasp.center_px.y,
                            r.grasp.angle_deg,
                            r.grasp.opening_px,
                            r.grasp_params.beta_deg,
                            r.grasp_params.finger_width_px,
                            r.grasp_params.min_opening_px,
                            r.grasp_params.max_opening_px,
                            p.toJson()};
  return std::hash<std::string>{}(j.dump());
}

void ExecutionDock::refresh() {
  if (!session_) return;
  stale_ = !shownToUser() && window()->isVisible();
  if (stale_) return;
  anim_->stop();
  ExecutionRequest r = executionRequestOf(*session_);
  if (r.frame) {
    const cv::Mat& img = r.frame->left_colour.empty() ? r.frame->left_gray : r.frame->left_colour;
    view_->setImage(widgets::toQImage(img));
  } else {
    view_->setImage({});
  }
  request_.reset();
  result_.reset();
  if (r.object) {
    try {
      result_ = simulateRequest(r);
      request_ = std::move(r);
    } catch (const std::exception& e) {  // a parameter the simulator refuses
      r.missing = QString::fromStdString(e.what());
    }
  }
  what_->setText(request_ ? request_->description : r.missing);
  key_ = inputKey();
  const int last = result_ ? std::max(0, static_cast<int>(result_->trace.size()) - 1) : 0;
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, last);
    slider_->setValue(last);  // the end state, which the verdict describes
  }
  slider_->setEnabled(result_.has_value());
  close_->setEnabled(result_.has_value());
  if (request_) {
    view_->focusOn(sceneBox(ExecutionObject::fromDescription(*request_->object), request_->grasp));
    if (request_->exec.samples > 0 && !(job_->result() && job_->resultKey() == key_))
      job_->request(*request_, key_);
  }
  redraw();
  updateVerdict();
}

void ExecutionDock::redraw() {
  if (!request_ || !result_) {
    view_->setLayers({});
    step_label_->setText(tr("-"));
    return;
  }
  const int step = slider_->value();
  const auto& trace = result_->trace;
  view_->setLayers(widgets::executionLayers(ExecutionObject::fromDescription(*request_->object),
                                            request_->grasp, *result_, step,
                                            request_->grasp_params.finger_width_px));
  if (trace.empty()) {
    step_label_->setText(tr("final state"));
    return;
  }
  const ExecutionStep& s =
      trace[static_cast<std::size_t>(std::clamp(step, 0, static_cast<int>(trace.size()) - 1))];
  step_label_->setText(tr("step %1 / %2 · %3 · opening %4 px")
                           .arg(step)
                           .arg(trace.size() - 1)
                           .arg(QString::fromStdString(s.phase))
                           .arg(s.half_opening1_px + s.half_opening2_px, 0, 'f', 1));
}

void ExecutionDock::updateVerdict() {
  if (!result_) {
    widgets::Verdict v;
    v.lines.push_back({what_->text(), QColor(), false});
    verdict_->setVerdict(std::move(v));
    return;
  }
  widgets::RobustShown robust;
  robust.samples = request_->exec.samples;
  robust.seed = request_->exec.seed;
  robust.computing = job_->pending(key_);
  if (job_->result() && job_->resultKey() == key_) robust.result = &*job_->result();
  verdict_->setVerdict(widgets::executionVerdict(*result_, robust));
}

bool ExecutionDock::robustPending() const { return job_->pending(key_); }

void ExecutionDock::animate() {
  const int next = slider_->value() + std::max(1, slider_->maximum() / kAnimationTicks);
  slider_->setValue(std::min(next, slider_->maximum()));
  if (slider_->value() >= slider_->maximum()) anim_->stop();
}

}  // namespace gw::app
