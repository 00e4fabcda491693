#pragma once
// The robust success of one grasp (execution/robust_success.hpp: N seeded
// perturbations of the grasp centre, angle, friction and object pose, each
// simulated) computed off the GUI and engine threads, for the Execution view.
// One job at a time: a request made while one runs replaces the queued one and
// starts when it finished, so a burst of selections costs at most two runs.
#include <optional>

#include "background_job.hpp"
#include "execution_request.hpp"

namespace gw::app {

class RobustSuccessJob : public BackgroundJob {
  Q_OBJECT
 public:
  explicit RobustSuccessJob(QObject* parent);
  ~RobustSuccessJob() override;
  /// Computes the robust success of `r` (r.exec.samples draws, r.exec.seed) for `key`.
  void request(const ExecutionRequest& r, quint64 key);
  /// The last result and the key it was asked for (nullopt before the first).
  const std::optional<RobustSuccess>& result() const { return result_; }
  quint64 resultKey() const { return result_key_; }
  /// A run for `key` is running or queued.
  bool pending(quint64 key) const {
    return (running() && running_key_ == key) || (queued_ && queued_key_ == key);
  }

 private:
  void startNow(const ExecutionRequest& r, quint64 key);
  std::optional<RobustSuccess> result_;
  quint64 result_key_ = 0, running_key_ = 0, queued_key_ = 0;
  std::optional<ExecutionRequest> queued_;
};

}  // namespace gw::app
