#include "pipeline/engine.hpp"

#include <chrono>

#include "common/error.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
}  // namespace

struct Engine::Impl {
  ParameterSet params;
  std::unique_ptr<FrameSource> source;
  std::optional<StereoCalibration> calib;
  std::optional<StereoFrame> frame;  ///< the current frame (for reprocess)
  double frame_source_ms = 0;
  std::shared_ptr<const FrameResult> last;
  bool ended = false;

  // Behavior state; *_before is the state before the current frame ran (for reprocess).
  struct State {
    GraspSearchResult last_search;
    ControlLaw control;
  } state, state_before;

  std::shared_ptr<const FrameResult> process(const StereoFrame& f, bool reprocessed);
};

Engine::Engine() : impl_(std::make_unique<Impl>()) {
  impl_->params.add(PerceptionParams::specs());
  impl_->params.add(GraspParams::specs());
  impl_->params.add(ControlParams::specs());
}

Engine::~Engine() = default;

ParameterSet& Engine::parameters() { return impl_->params; }
const ParameterSet& Engine::parameters() const { return impl_->params; }

void Engine::setSource(std::unique_ptr<FrameSource> src) {
  impl_->source = std::move(src);
  reset();
}

void Engine::openScene(const std::string& scene_json) {
  throw InputError(scene_json, "simulated scenes are not available in this build yet");
}

const FrameSource* Engine::source() const { return impl_->source.get(); }

void Engine::setCalibration(const StereoCalibration& calib) {
  calib.validate();
  impl_->calib = calib;
}
const std::optional<StereoCalibration>& Engine::calibration() const { return impl_->calib; }

std::shared_ptr<const FrameResult> Engine::last() const { return impl_->last; }

void Engine::reset() {
  Impl& m = *impl_;
  if (m.source) m.source->rewind();
  m.frame.reset();
  m.last.reset();
  m.ended = false;
  m.state = Impl::State{};
  m.state_before = Impl::State{};
}

bool Engine::finished() const { return impl_->ended; }

std::shared_ptr<const FrameResult> Engine::step() {
  Impl& m = *impl_;
  if (!m.source || m.ended) return nullptr;
  const auto t0 = Clock::now();
  std::optional<StereoFrame> f = m.source->next();
  m.frame_source_ms = msSince(t0);
  if (!f) {
    m.ended = true;
    return nullptr;
  }
  m.frame = std::move(f);
  m.state_before = m.state;
  auto r = m.process(*m.frame, false);
  m.last = r;
  return r;
}

std::shared_ptr<const FrameResult> Engine::reprocess() {
  Impl& m = *impl_;
  if (!m.frame) return nullptr;
  m.state = m.state_before;
  auto r = m.process(*m.frame, true);
  m.last = r;
  return r;
}

std::shared_ptr<const FrameResult> Engine::Impl::process(const StereoFrame& f, bool reprocessed) {
  const auto t_total = Clock::now();
  auto r = std::make_shared<FrameResult>();
  r->frame_index = f.index;
  r->time_s = f.time_s;
  r->reprocessed = reprocessed;
  r->source_description = source ? source->description() : std::string();
  r->timings.source_ms = reprocessed ? 0.0 : frame_source_ms;
  for (const auto& e : f.errors) r->messages.push_back(e);
  if (!f.usable()) {
    r->messages.push_back("frame " + std::to_string(f.index) + " is not usable: skipped");
    r->timings.total_ms = msSince(t_total) + r->timings.source_ms;
    return r;
  }
  r->left_gray = f.left;
  r->right_gray = f.right;

  const PerceptionParams pp = PerceptionParams::fromParameters(params);
  auto t = Clock::now();
  r->left_perception = perceive(f.left, pp);
  r->timings.perception_left_ms = msSince(t);
  if (f.stereo()) {
    t = Clock::now();
    r->right_perception = perceive(f.right, pp);
    r->timings.perception_right_ms = msSince(t);
  }
  if (r->left_perception.status != PerceptionStatus::Ok) r->messages.push_back("left: " + r->left_perception.message);
  if (f.stereo() && r->right_perception.status != PerceptionStatus::Ok)
    r->messages.push_back("right: " + r->right_perception.message);

  // Grasp search on the left image (tracking grows here).
  t = Clock::now();
  if (const ObjectDescription* obj = r->left_perception.selectedObject()) {
    state.last_search = GraspSearch(GraspParams::fromParameters(params)).search(*obj);
    r->search_ran = true;
  }
  r->left_search = state.last_search;
  r->timings.tracking_ms = msSince(t);
  if (const Grasp* g = r->left_search.selectedGrasp()) {
    r->grasp[0].valid = true;
    r->grasp[0].p1_px = g->p1_px;
    r->grasp[0].p2_px = g->p2_px;
    r->grasp[0].status = "searched";
  } else if (r->search_ran) {
    r->messages.push_back("grasp search: " + r->left_search.message);
  }

  r->timings.total_ms = msSince(t_total) + r->timings.source_ms;
  return r;
}

}  // namespace gw
