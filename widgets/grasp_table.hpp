#pragma once
// The grasp candidates table (thesis table 5.2): one row per evaluated grasp,
// best first: type, alpha1, alpha2, beta1, beta2, gamma, opening, quality and
// the failing criteria (the failing cells are bold red). Selecting a row emits
// graspSelected(index) so the session shows that grasp on the image.
#include <QWidget>
#include <memory>

#include "pipeline/frame_result.hpp"

class QTableView;
class QLabel;

namespace gw::widgets {

class GraspTableModel;

class GraspTable : public QWidget {
  Q_OBJECT
 public:
  explicit GraspTable(QWidget* parent = nullptr);
  void setFrame(std::shared_ptr<const FrameResult> f, int selected_grasp);
  void setSelectedGrasp(int index);  ///< without emitting graspSelected
  int rowCount() const;
  QTableView* view() const { return view_; }
  /// CSV of the shown grasps (header line + one line per grasp).
  QString toCsv() const;

 signals:
  void graspSelected(int index);

 private:
  QTableView* view_ = nullptr;
  QLabel* status_ = nullptr;
  GraspTableModel* model_ = nullptr;
  bool updating_ = false;
};

}  // namespace gw::widgets
