#pragma once
// Plots over time of the visual servoing (thesis figs. 6.9-6.10), live while
// running: the velocity screw sent to the gripper (linear m/s on the left
// axis, angular rad/s on the right), the feature-error norm ||s - s*|| and the
// max pixel error, and the grasp-point trajectories in each image with their
// targets (square markers p1*, p2*, one per computed target). Built from the
// session's history up to the current frame.
#include <QWidget>
#include <deque>
#include <memory>

#include "pipeline/frame_result.hpp"

class QCustomPlot;
class QCPCurve;

namespace gw::widgets {

using FrameHistory = std::deque<std::shared_ptr<const FrameResult>>;

class VelocityPlot : public QWidget {
  Q_OBJECT
 public:
  explicit VelocityPlot(QWidget* parent = nullptr);
  /// Frames [0, current] of the history are plotted.
  void setHistory(const FrameHistory& h, int current);
  QCustomPlot* velocityPlot() const { return vel_; }
  QCustomPlot* errorPlot() const { return err_; }
  int sampleCount() const { return samples_; }

 private:
  QCustomPlot* vel_ = nullptr;
  QCustomPlot* err_ = nullptr;
  int samples_ = 0;
};

class TrajectoryPlot : public QWidget {
  Q_OBJECT
 public:
  explicit TrajectoryPlot(QWidget* parent = nullptr);
  void setHistory(const FrameHistory& h, int current);
  QCustomPlot* plot(int side) const { return plots_[side]; }
  /// Target markers of p1* (point 0) / p2* (point 1) in image `side`: one per
  /// computed target, in history order (u = key, v = value, px).
  QCPCurve* targetCurve(int side, int point) const { return target_curves_[side][point]; }

 private:
  QCustomPlot* plots_[2] = {nullptr, nullptr};
  QCPCurve* target_curves_[2][2] = {{nullptr, nullptr}, {nullptr, nullptr}};
};

}  // namespace gw::widgets
