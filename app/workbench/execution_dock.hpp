#pragma once
// The Execution view: the shown frame's selected grasp closed by the planar
// execution simulator (execution/grasp_execution.hpp). The left image with the
// jaws, the object's contour as the trace moves it, the contacts and their
// friction cones (widgets/execution_overlays.hpp draws the plain result); Close
// animates the trace, the time slider scrubs it; the verdict (outcome and reason,
// pose change, epsilon, success probability) beside it. The traced simulation
// runs on the GUI thread (one run); the robust success (N seeded perturbed runs)
// on a RobustSuccessJob. The friction, samples, seed and gripper profile are
// parameters: edits are undoable through the Session like the parameter panel's.
// The dock only listens to the Session (frame, selection, parameters).
#include <optional>

#include "docks.hpp"
#include "execution_request.hpp"

class QDoubleSpinBox;
class QPushButton;
class QSlider;
class QSpinBox;
class QSplitter;
class QTimer;
class QToolButton;

namespace gw::widgets {
class TeachingView;
class VerdictView;
}  // namespace gw::widgets

namespace gw::app {

class RobustSuccessJob;

class ExecutionDock : public SessionDock {
  Q_OBJECT
 public:
  explicit ExecutionDock(QWidget* parent);
  ~ExecutionDock() override;
  void setSession(Session* s) override;

  widgets::TeachingView* view() const { return view_; }
  widgets::VerdictView* verdict() const { return verdict_; }
  QSlider* timeSlider() const { return slider_; }
  QPushButton* closeButton() const { return close_; }
  /// The request and the traced result shown (nullopt: nothing to execute).
  const std::optional<ExecutionRequest>& request() const { return request_; }
  const std::optional<ExecutionResult>& result() const { return result_; }
  /// The robust success of the shown grasp is being computed.
  bool robustPending() const;
  /// Rebuilds the request from the Session and simulates it now.
  void refresh();
  /// Loads a gripper profile file into the grasp parameters (one undoable edit); false
  /// (logged, nothing changed) for a bad file.
  bool loadGripperProfile(const QString& path);

 signals:
  void robustReady();  ///< the success probability of the shown grasp arrived

 private:
  QWidget* buildSettings(QWidget* parent);
  void connectSettings();
  void syncSettings();
  void redraw();  ///< layers and step label at the slider's position
  void updateVerdict();
  void animate();
  quint64 inputKey() const;
  widgets::TeachingView* view_ = nullptr;
  widgets::VerdictView* verdict_ = nullptr;
  QSplitter* split_ = nullptr;
  QLabel* what_ = nullptr;
  QLabel* step_label_ = nullptr;
  QLabel* gripper_label_ = nullptr;
  QPushButton* close_ = nullptr;
  QSlider* slider_ = nullptr;
  QDoubleSpinBox* mu_ = nullptr;
  QDoubleSpinBox* px_per_mm_ = nullptr;
  QSpinBox* samples_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QToolButton* gripper_ = nullptr;
  QTimer* anim_ = nullptr;
  RobustSuccessJob* job_ = nullptr;
  std::optional<ExecutionRequest> request_;
  std::optional<ExecutionResult> result_;
  quint64 key_ = 0;
  bool stale_ = false;  ///< a refresh was skipped while hidden
};

}  // namespace gw::app
