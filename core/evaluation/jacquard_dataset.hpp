#pragma once
// Jacquard-format grasp datasets (Depierre et al., IROS 2018): per view
// `<i>_<object>_RGB.png`, optional `<i>_<object>_mask.png` (0/255, the true
// object mask) and `<i>_<object>_grasps.txt`, one grasp a line
// `x;y;theta;opening;jaw` (x = column, y = row, px; opening and jaw px;
// theta deg, clockwise on screen: the opening direction is (cos theta,
// sin theta) in (x, y) with y down, as GG-CNN reads these files: its
// Grasp(angle = -theta) is counter-clockwise and puts the jaws at
// (x -+ L/2 cos angle, y +- L/2 sin angle)). The dev data's README writes
// (cos(-theta), sin(-theta)); the ground truth says otherwise: on the ladder
// views the theta grasps cross a rail or a rung, the -theta ones cut it at
// ~45 deg (test JacquardFile.DevGraspsCrossTheObjectAtTheReadAngle).
#include <string>
#include <vector>

#include "grasp/grasp_rectangle.hpp"

namespace gw {

struct DatasetView {
  std::string name;         ///< file stem without "_RGB", e.g. "0_ffe702c0..."
  std::string rgb_path;     ///< the colour image
  std::string mask_path;    ///< "" when the view has no mask
  std::string grasps_path;  ///< the ground-truth grasps
};

/// Every view under `folder` (searched recursively: any `*_RGB.png` with a
/// `*_grasps.txt` beside it), sorted by path. InputError naming the folder
/// when it is missing or holds no view.
std::vector<DatasetView> listJacquardViews(const std::string& folder);

/// Reads a grasps file into rectangles: center (x, y), angle_deg = theta
/// (GraspRectangle's convention), opening_px, jaw_px. InputError naming the
/// file and line for a malformed line; an empty file is an error too.
std::vector<GraspRectangle> readJacquardGrasps(const std::string& path);

}  // namespace gw
