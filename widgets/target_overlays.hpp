#pragma once
// Overlay layers of the target generator and the tracking window (thesis 6.4,
// alg. 5.2), built from one FrameResult; used by buildOverlays().
//
// side 0 = left image, 1 = right image. All points are the FrameResult's own
// pixel coordinates (u right, v down); non-finite points are skipped.
//   "landmark"        f.target.landmark_px[side]: the segment p_ln1 p_ln2 (first shape,
//                     Segments), an arrow from its centre along the image normal on the
//                     free-space side (towards the target grasp centre, else towards the
//                     image centre) and the label "landmark".
//   "target_grasp"    f.target.target_px[side]: p1*, p2* as square markers (first shape,
//                     Points {p1*, p2*}), thin dashed lines current -> target
//                     (f.grasp[side].p1_px -> p1*, p2_px -> p2*): the error the servo law
//                     drives to zero, and the labels "p1*", "p2*".
//   "target_box"      f.target.target_box_px[side]: polygon p_bb1*..p_bb4* (first shape),
//                     the current object's box aligned with the grasp line (second shape,
//                     dashed): f.target.current_box_px[side] on the frame the target was
//                     computed, on later frames the same construction (alg. 6.3) on this
//                     frame's contour and grasp (the kept box would be stale); infeasible
//                     targets in a warning colour with the reason text next to the box.
//   "tracking_window" left only, f.left_tracking->window: one Segments shape {p1, p2} per
//                     entry (oldest first) at its last applied position, the applied entry
//                     (window_entry_id) wider, with a label "#id · f<failed>" per entry.
// Shapes are only added when the target ran and is valid (landmark: whenever the
// target generator had a landmark), resp. when the tracker ran.
#include "pipeline/frame_result.hpp"
#include "widgets/overlay.hpp"

namespace gw::widgets {

/// Colours shared with the trajectory plot (p1 red, p2 blue, as in fig. 6.10).
QColor graspPointColor(int point);
/// True when the target of f is drawn for a side (target_ran and valid()).
bool targetShown(const FrameResult& f);

void addLandmarkShapes(OverlayLayer& layer, const FrameResult& f, int side);
void addTargetGraspShapes(OverlayLayer& layer, const FrameResult& f, int side);
void addTargetBoxShapes(OverlayLayer& layer, const FrameResult& f, int side);
void addTrackingWindowShapes(OverlayLayer& layer, const FrameResult& f, int side);

}  // namespace gw::widgets
