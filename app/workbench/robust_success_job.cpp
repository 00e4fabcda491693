#include "robust_success_job.hpp"

namespace gw::app {

RobustSuccessJob::RobustSuccessJob(QObject* parent) : BackgroundJob(tr("a robust-success run"), parent) {
  connect(this, &BackgroundJob::finished, this, [this] {
    if (!queued_) return;
    ExecutionRequest next = std::move(*queued_);
    queued_.reset();
    startNow(next, queued_key_);
  });
}

RobustSuccessJob::~RobustSuccessJob() { stop(); }

void RobustSuccessJob::request(const ExecutionRequest& r, quint64 key) {
  if (running()) {
    if (running_key_ == key) {  // that one is being computed
      queued_.reset();
      return;
    }
    queued_ = r;
    queued_key_ = key;
    return;
  }
  startNow(r, key);
}

void RobustSuccessJob::startNow(const ExecutionRequest& r, quint64 key) {
  if (!r.object || !begin(r.exec.samples > 0 ? std::string() : "robust success: samples must be > 0")) return;
  running_key_ = key;
  // The worker owns copies: the frame (and so the object) stays alive while it runs.
  const ExecutionObject obj = ExecutionObject::fromDescription(*r.object);
  const GripperProfile gripper = gripperOf(r.grasp_params);
  ExecutionParams p = r.exec;
  p.mu = frictionFor(r.exec, r.grasp_params.beta_deg);
  p.record_trace = false;
  const ExecutionGrasp g = r.grasp;
  launch(p.samples, [this, obj, gripper, p, g, key] {
    const RobustSuccess s = robustSuccess(obj, g, gripper, p);
    deliver([this, s, key] {
      result_ = s;
      result_key_ = key;
      return QString();
    });
  });
}

}  // namespace gw::app
