#pragma once
// The Objects dock: every object the segmentation found in the left image, each with its own
// grasp (core/evaluation/object_grasps.hpp, the rows of `grasp-cli search`'s "objects_found").
// One row per object: index, selected (the perception's choice, marked ★), cut by the image
// border (marked; with the floor model such an object is not eligible while a whole one
// exists), eligible, area, centroid, its first-ranked grasp (p1, p2, opening, quality) and the
// search's status. The selected object's grasp is the frame's own search; every other object
// is searched here with the session's grasp parameters, only while the dock is shown and once
// per frame. It only listens to the Session; its column layout is saved in session files
// ("objects" panel).
#include <memory>
#include <vector>

#include "docks.hpp"
#include "evaluation/object_grasps.hpp"

namespace gw::app {

class ObjectsDock : public SessionDock {
  Q_OBJECT
 public:
  explicit ObjectsDock(QWidget* parent);
  void setSession(Session* s) override;

  /// Recomputes the rows of the current frame (also when hidden: tests, --dock screenshots).
  void refresh();
  const std::vector<ObjectGrasp>& rows() const { return rows_; }
  QTableWidget* table() const { return table_; }
  QLabel* summaryLabel() const { return summary_; }
  nlohmann::json settings() const;
  void restoreSettings(const nlohmann::json& j);

  /// The cells of one row: object, selected, border, eligible, area px², centroid px, p1, p2,
  /// opening px, quality, status.
  static QStringList rowCells(const ObjectGrasp& r);

 private:
  void fill();

  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  std::vector<ObjectGrasp> rows_;
  FramePtr shown_;      ///< the frame rows_ belong to
  bool stale_ = false;  ///< a frame arrived while hidden
};

}  // namespace gw::app
