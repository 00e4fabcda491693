#pragma once
// The tracking of one frame (algorithm 5.2, thesis 5.4): the status, the window
// entry applied, the attempts, whether a grasp search ran, the translation
// method with its diagnostics (moments: rotation, scale, axis ambiguity;
// homography: correspondences, inliers, fit error), and the tracking window
// contents as a table (oldest first): id, found at frame, last applied frame,
// failed criteria when last applied, p1 / p2 (px) and the "applied" marker.
// Reads only f.left_tracking and f.grasp (plain result structs).
#include <QWidget>

#include "pipeline/frame_result.hpp"

class QLabel;
class QTableWidget;

namespace gw::widgets {

class TrackingView : public QWidget {
  Q_OBJECT
 public:
  explicit TrackingView(QWidget* parent = nullptr);
  /// nullptr clears the view.
  void setFrame(const FrameResult* f);
  QTableWidget* windowTable() const { return window_; }
  /// The details line(s) shown above the table (rich text).
  QString details() const;

 private:
  QLabel* details_ = nullptr;
  QTableWidget* window_ = nullptr;
};

/// "moments: rotation 3.2 deg, scale 1.010, axis direction resolved" /
/// "homography: 42 correspondences, 38 inliers, fit error 0.61 px"; empty when no translation ran.
QString translationSummary(const TranslationDiagnostics& d);

}  // namespace gw::widgets
