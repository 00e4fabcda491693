#include "pipeline/engine.hpp"

#include "common/elapsed.hpp"
#include "common/param_table.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "pipeline/behavior.hpp"
#include "pipeline/contour_cache.hpp"
#include "pipeline/ground_truth.hpp"
#include "pipeline/kept_frames.hpp"
#include "pipeline/loop_execution.hpp"
#include "simulation/robot_actuator.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {

namespace {
using Clock = std::chrono::steady_clock;

}  // namespace

struct Engine::Impl {
  ParameterSet params;
  std::unique_ptr<FrameSource> source;
  SimulatedWorld* world = nullptr;  ///< = source when it is a simulated world
  std::optional<StereoCalibration> calib_override;
  std::optional<LandmarkSegment> landmark_loaded, landmark_active;
  std::optional<StereoFrame> frame;  ///< the current frame (for reprocess)
  double frame_source_ms = 0;
  std::shared_ptr<const FrameResult> last;
  bool ended = false;
  std::optional<Eigen::Isometry3d> wMe_star;
  std::string render_applied;         ///< "simulation" parameter values last given to the world
  std::uint64_t render_checked = 0;   ///< params.revision() when render_applied was last compared
  std::uint64_t behavior_pushed = 0;  ///< params.revision() last copied into the behavior (0: none)
  ParamCache<TargetParams> target_params;
  ParamCache<ControlParams> control_params;
  ParamCache<ContourRepresentationParams> contour_params;
  ParamCache<LoopExecutionParams> loop_execution;
  /// The grasp closed at convergence (servo_execute), the converged frame it closed on, and
  /// the index of the frame that shows it (-1 until it is rendered).
  std::optional<LoopExecution> execution;
  std::shared_ptr<const FrameResult> execution_base;
  int execution_frame = -1;
  ContourGaProgress contour_progress;
  ContourCache contour;  ///< the left object's contour representation, reused while unchanged

  std::string renderValues() const {
    std::string v;
    for (const auto& sp : params.specs())
      if (sp.group == "simulation") v += sp.name + "=" + toString(params.value(sp.name)) + ";";
    return v;
  }
  /// Gives changed "simulation" parameters to the simulated world (next frame renders with them).
  void applyRender() {
    if (!world || params.revision() == render_checked) return;
    render_checked = params.revision();
    const std::string v = renderValues();
    if (v == render_applied) return;
    world->setRenderSettings(RenderSettings::fromParameters(params));
    render_applied = v;
  }

  BehaviorState state, state_before;               ///< state_before: before the current frame ran
  std::optional<LandmarkSegment> landmark_before;  ///< landmark_active when state_before was taken
  StageTimings timings;
  std::unique_ptr<Task> task;
  HeadFrameSensor* head = nullptr;
  RecorderActuator* recorder = nullptr;
  RobotActuator* robot = nullptr;
  std::function<std::unique_ptr<Actuator>()> make_remote_robot;  ///< setRobotActuator()
  bool observing = false;                                        ///< observeSource(): no robot

  KeptFrames kept;  ///< the frames reprocessFrame() can re-run

  void buildTask() {
    task = std::make_unique<Task>();
    head = static_cast<HeadFrameSensor*>(&task->addSensor(std::make_unique<HeadFrameSensor>()));
    task->setBehavior(makeBehavior(state, timings));
    recorder = static_cast<RecorderActuator*>(&task->addActuator(std::make_unique<RecorderActuator>()));
    const auto headToBehavior = [&](auto port) {
      task->connect(at(stage::kStereoHead, port), at(stage::kBehavior, port));
    };
    headToBehavior(ports::kLeft);
    headToBehavior(ports::kRight);
    headToBehavior(ports::kCalibration);
    const auto record = [&](auto port) {
      task->connect(at(stage::kBehavior, port), at(stage::kRecorder, port));
    };
    record(ports::kLeftPerception);
    record(ports::kRightPerception);
    record(ports::kLeftGrasp);
    record(ports::kRightGrasp);
    record(ports::kLeftTracking);
    record(ports::kSearch);
    record(ports::kSearchRan);
    record(ports::kTarget);
    record(ports::kControl);
    robot = nullptr;
    if (world) {
      robot =
          static_cast<RobotActuator*>(&task->addActuator(std::make_unique<RobotActuator>(world->robot())));
      task->connect(at(stage::kBehavior, kVelocityPort), at(kRobotActuatorName, kVelocityPort));
    } else if (make_remote_robot && !observing) {
      task->addActuator(make_remote_robot());
      task->connect(at(stage::kBehavior, kVelocityPort), at(kRobotActuatorName, kVelocityPort));
    }
    task->validate();
    behavior_pushed = 0;
  }

  std::optional<StereoCalibration> calibration() const {
    if (calib_override) return calib_override;
    if (source) return source->calibration();
    return std::nullopt;
  }

  std::shared_ptr<const FrameResult> process(const StereoFrame& f, bool reprocessed);

  /// The parameters as they are now (FrameResult::parameters): one copy per revision, shared
  /// by the frames run with it (a copy keeps its source's revision).
  std::shared_ptr<const ParameterSet> params_snapshot;
  std::shared_ptr<const ParameterSet> parametersNow() {
    if (!params_snapshot || params_snapshot->revision() != params.revision())
      params_snapshot = std::make_shared<const ParameterSet>(params);
    return params_snapshot;
  }

  /// The frame after the grasp closed: rendered with the object where the squeeze left it
  /// (the robot holds still), the last frame of the run.
  std::shared_ptr<const FrameResult> showExecution() {
    world->robot().stop();
    frame = source->next();
    ended = true;
    if (!frame) return nullptr;
    execution_frame = frame->index;
    last = executionFrame(*execution_base, *frame, *execution, params);
    return last;
  }
};

Engine::Engine() : impl_(std::make_unique<Impl>()) {
  impl_->params.add(behaviorParameterSpecs());
  impl_->params.add(RenderSettings::specs());   // group "simulation": used when the source is a scene
  impl_->params.add(ExecutionParams::specs());  // group "execution": the simulator (core/execution)
  impl_->params.add(LoopExecutionParams::specs());
  impl_->buildTask();
}

Engine::~Engine() = default;

ParameterSet& Engine::parameters() { return impl_->params; }
const ParameterSet& Engine::parameters() const { return impl_->params; }

void Engine::setContourProgress(ContourGaProgress progress) { impl_->contour_progress = std::move(progress); }

void Engine::setRobotActuator(std::function<std::unique_ptr<Actuator>()> make) {
  impl_->make_remote_robot = std::move(make);
}

void Engine::setSource(std::unique_ptr<FrameSource> src) {
  impl_->observing = false;
  impl_->world = dynamic_cast<SimulatedWorld*>(src.get());
  impl_->source = std::move(src);
  if (impl_->world) {
    impl_->world->setScriptEnabled(false);                     // closed loop: the behavior drives the robot
    impl_->world->scene().render.toParameters(impl_->params);  // the panel shows the scene's settings
    impl_->render_applied = impl_->renderValues();
  }
  impl_->buildTask();
  reset();
}

void Engine::observeSource(std::unique_ptr<FrameSource> src) {
  impl_->world = nullptr;  // a world is then only a source: its script runs, no robot actuator
  impl_->observing = true;
  impl_->source = std::move(src);
  impl_->buildTask();
  reset();
}

void Engine::openScene(const std::string& scene_json) { setSource(SimulatedWorld::fromFile(scene_json)); }

const FrameSource* Engine::source() const { return impl_->source.get(); }

void Engine::setCalibration(const StereoCalibration& calib) {
  calib.validate();
  impl_->calib_override = calib;
}
const std::optional<StereoCalibration>& Engine::calibration() const { return impl_->calib_override; }

void Engine::setLandmark(std::optional<LandmarkSegment> lm) { impl_->landmark_loaded = std::move(lm); }
const std::optional<LandmarkSegment>& Engine::landmark() const { return impl_->landmark_loaded; }

std::shared_ptr<const FrameResult> Engine::last() const { return impl_->last; }

void Engine::reset() {
  Impl& m = *impl_;
  if (m.source) m.source->rewind();
  m.frame.reset();
  m.last.reset();
  m.ended = false;
  m.wMe_star.reset();
  m.execution.reset();
  m.execution_base.reset();
  m.execution_frame = -1;
  m.state = BehaviorState();
  m.state_before = BehaviorState();
  m.landmark_active.reset();
  m.landmark_before.reset();
  m.kept.clear();
  if (m.task) m.task->reset();
}

void Engine::setKeptFrames(int frames) { impl_->kept.setCapacity(frames); }

std::shared_ptr<const FrameResult> Engine::reprocessFrame(int frame_index) {
  Impl& m = *impl_;
  if (m.frame && m.frame->index == frame_index) return reprocess();
  const KeptFrame* it = m.kept.find(frame_index);
  if (!it) return nullptr;
  // Swap the past state in, run, and put the live state back whatever happens.
  BehaviorState live = m.state;
  const std::optional<LandmarkSegment> live_landmark = m.landmark_active;
  const std::optional<Eigen::Isometry3d> live_star = m.wMe_star;
  m.state = it->before;
  m.wMe_star = it->wMe_star_before;
  m.landmark_active = it->landmark_before;  // a changed landmark is re-applied by process()
  if (m.robot) m.robot->setMuted(true);
  struct Restore {
    Impl& m;
    BehaviorState& live;
    const std::optional<LandmarkSegment>& lm;
    const std::optional<Eigen::Isometry3d>& star;
    ~Restore() {
      m.state = std::move(live);
      m.landmark_active = lm;
      m.wMe_star = star;
      if (m.robot) m.robot->setMuted(false);
    }
  } restore{m, live, live_landmark, live_star};
  return m.process(it->frame, true);
}

bool Engine::finished() const { return impl_->ended; }

std::shared_ptr<const FrameResult> Engine::step() {
  Impl& m = *impl_;
  if (!m.source || m.ended) return nullptr;
  if (m.execution) return m.showExecution();
  m.applyRender();
  const auto t0 = Clock::now();
  std::optional<StereoFrame> f = m.source->next();
  m.frame_source_ms = msSince(t0);
  if (!f) {
    m.ended = true;
    return nullptr;
  }
  m.frame = std::move(f);
  m.state_before = m.state;
  m.landmark_before = m.landmark_active;
  if (m.kept.capacity() > 0) m.kept.keep(KeptFrame{*m.frame, m.state_before, m.wMe_star, m.landmark_before});
  auto r = m.process(*m.frame, false);
  m.last = r;
  if (m.world && r->control_ran && r->control.state == ControlState::Converged) {
    if (m.loop_execution.get(m.params).execute) {
      m.execution = executeInWorld(*m.world, *r, m.params);  // the next step() shows it
      m.execution_base = r;
    } else {
      m.ended = true;
    }
  }
  return r;
}

std::shared_ptr<const FrameResult> Engine::reprocess() {
  Impl& m = *impl_;
  if (!m.frame) return nullptr;
  if (m.execution && m.frame->index == m.execution_frame) {
    m.last = executionFrame(*m.execution_base, *m.frame, *m.execution, m.params);
    return m.last;
  }
  m.state = m.state_before;
  m.landmark_active = m.landmark_before;  // a changed landmark is re-applied by process()
  auto r = m.process(*m.frame, true);
  m.last = r;
  return r;
}

namespace {
/// The stages' problems of this frame, as lines of FrameResult::messages.
void addStageMessages(FrameResult& r, bool stereo) {
  for (int c = 0; c < 2; ++c) {
    const PerceptionResult& p = c == 0 ? r.left_perception : r.right_perception;
    if ((c == 0 || stereo) && p.status != PerceptionStatus::Ok)
      r.messages.push_back(std::string(c == 0 ? "left: " : "right: ") + p.message);
  }
  if (r.search_ran && !r.left_search.selectedGrasp())
    r.messages.push_back("grasp search: " + r.left_search.message);
  if (r.target_ran && r.target.computed_this_frame && !r.target.message.empty())
    r.messages.push_back(std::string("target ") + toString(r.target.status) + ": " + r.target.message);
  if (r.control_ran && r.control.state == ControlState::Stopped && stereo)
    r.messages.push_back(std::string("control stopped (") + toString(r.control.reason) +
                         "): " + r.control.reason_text);
  if (r.control_ran && !r.control.rank_note.empty() && r.control.state != ControlState::Stopped)
    r.messages.push_back(r.control.rank_note);
  if (r.control_ran && !r.control.dof_warning.empty() && (r.target.computed_this_frame || r.frame_index == 0))
    r.messages.push_back("warning: " + r.control.dof_warning);  // once per target, not every frame
}
}  // namespace

std::shared_ptr<const FrameResult> Engine::Impl::process(const StereoFrame& f, bool reprocessed) {
  const auto t_total = Clock::now();
  auto r = std::make_shared<FrameResult>();
  r->frame_index = f.index;
  r->time_s = f.time_s;
  r->reprocessed = reprocessed;
  r->source_description = source ? source->description() : std::string();
  r->parameters = parametersNow();
  for (const auto& e : f.errors) r->messages.push_back(e);
  if (!f.usable()) {
    r->messages.push_back("frame " + std::to_string(f.index) + " is not usable: skipped");
    r->timings.source_ms = reprocessed ? 0.0 : frame_source_ms;
    r->timings.total_ms = msSince(t_total) + r->timings.source_ms;
    return r;
  }
  r->left_gray = f.left;
  r->right_gray = f.right;
  if (!f.stereo()) r->left_colour = f.left_colour;  // a mono colour image: perceived and shown in colour

  const std::optional<StereoCalibration> calib = calibration();
  // Landmark: learned/loaded, else the default one of the target parameters.
  std::optional<LandmarkSegment> lm = landmark_loaded;
  if (!lm && calib) {
    const TargetParams& tp = target_params.get(params);
    lm = landmarkFromEndEffector(*calib, tp.landmark_depth_m, tp.landmark_offset_y_m, tp.landmark_length_m);
  }
  if (lm != landmark_active) {
    state.target.setLandmark(lm);
    landmark_active = lm;
  }
  if (world) {  // 6-d.o.f. control needs a 6-d.o.f. robot
    RobotLimits lim = world->robot().limits();
    lim.four_dof = control_params.get(params).dof != 6;
    world->robot().setLimits(lim);
  }

  // Run the task (sensor -> behavior -> actuators) with the current parameters.
  Filter& behavior = *task->behavior();
  if (behavior_pushed != params.revision()) {  // once per edit, not every frame
    for (const auto& s : behavior.parameters().specs())
      behavior.parameters().set(s.name, params.value(s.name));
    behavior_pushed = params.revision();
  }
  timings = StageTimings{};
  const cv::Mat& left = r->left_colour.empty() ? f.left : r->left_colour;  // stereo stays gray
  head->set(HeadOutput{left, f.stereo() ? f.right : cv::Mat(), f.stereo() ? calib : std::nullopt});
  task->step();
  recorder->fill(*r);
  r->timings = timings;
  r->timings.source_ms = reprocessed ? 0.0 : frame_source_ms;
  contour.represent(*r, contour_params.get(params), params, contour_progress);

  addStageMessages(*r, f.stereo());

  if (world && calib) fillGroundTruth(*r, *world, *calib, f, wMe_star);
  r->timings.total_ms = msSince(t_total) + r->timings.source_ms;
  return r;
}

}  // namespace gw
