#pragma once
// Per-frame results as CSV: one writer for `grasp-cli servo --csv` and the
// workbench's File > Export > Per-frame results. One header line, then one row per
// FrameResult, columns:
//   time_s; the image features s = (x1l,y1l,x2l,y2l,x1r,y1r,x2r,y2r) px and their
//   targets s* (…_star) px (thesis eq. 6.4); the velocity screw in the gripper frame
//   e (vx_mps … wz_radps); error_norm (|s - s*|), pixel_error_px (max over the 4 image
//   points); control_state, stop_reason (when stopped); tracking status left/right;
//   position_error_m, yaw_error_deg (simulated ground truth, NaN when unknown);
//   frame, reprocessed (0/1); threshold/objects/perception status per image; grasps,
//   stable (candidates with no failed criterion), selected_quality (empty when none);
//   left/right_grasp_valid, control_ran (0/1); total_ms; region_left, full_reason_left,
//   region_right, full_reason_right: "window" (tracking window) or "full" (whole image) and why
//   a loop frame was whole (PerceptionRegionUse, perception/perception_region.hpp);
//   execution_outcome (holds, slips, blocked, misses), execution_reason, execution_rotation_deg,
//   execution_translation_m (the object's motion on its plane), execution_epsilon: on the frame
//   that shows the grasp closed at convergence (servo_execute), empty on the others.
// Text fields are quoted ("" doubles a quote); numbers use %.9g for features and
// velocities, %.6g elsewhere.
#include <string>

#include "pipeline/frame_result.hpp"

namespace gw {

class FrameCsv {
 public:
  FrameCsv();
  static const std::string& header();  ///< the first line, with '\n'
  void add(const FrameResult& r);      ///< appends one row
  int rows() const { return rows_; }
  const std::string& text() const { return text_; }  ///< header + rows
  void save(const std::string& path) const;          ///< atomic; InputError naming the file

 private:
  std::string text_;
  int rows_ = 0;
};

}  // namespace gw
