#pragma once
// Landmark learning, thesis algorithm 6.1 (6.4.5, fig. 6.7): from a
// left/right pair of images of a rectangular template, one side of which is about
// the maximum finger opening and lies nearest to the image border where the fingers
// are (or would be), find in each image
//   1. the contour of the template (primary visual perception, 4.2),
//   2. its four corners, by curvature: local minima of the k-torsion curvature angle
//      (grasp/curvature.hpp, 180 deg = flat) below corner_max_deg, one per
//      neighbourhood of k points,
//   3. the side (two consecutive corners) whose midpoint is closest to the given
//      image border line,
// and return its corners as the landmark endpoints p_ln1, p_ln2.
// Depth: the given --depth, or else the mean Z of the triangulated endpoints.
// Bad templates give a reason: no object, touching the border, not four clear
// corners, not rectangular, two sides equally close to the border, bad disparity.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "perception/perception.hpp"
#include "target/landmark.hpp"

namespace gw {

struct LandmarkLearningParams {
  PerceptionParams perception;
  double corner_max_deg = 135;           ///< a corner's curvature angle must be below this
  double max_corner_deviation_deg = 20;  ///< |interior angle - 90| allowed at each corner
  double ambiguity_px = 5;               ///< the closest side must beat the next one by this much
};

/// Result for one image.
struct LandmarkImageResult {
  bool ok = false;
  std::string reason;                      ///< why not, with numbers
  std::vector<cv::Point2d> contour;        ///< the template contour (px)
  std::vector<cv::Point2d> corners;        ///< corners found (in contour order)
  std::vector<double> corner_angles_deg;   ///< curvature angle at each corner
  int side = -1;                           ///< index i of the selected side (corners i, i+1)
  std::array<cv::Point2d, 2> endpoints{};  ///< ordered as in landmark.hpp
  double side_distance_px = 0;             ///< midpoint distance to the border line
};

LandmarkImageResult learnLandmarkImage(const cv::Mat& image, ImageBorder border,
                                       const LandmarkLearningParams& params = {});

struct LandmarkLearningResult {
  bool ok = false;
  std::string reason;  ///< "left image: only 3 clear corners ..." etc.
  LandmarkSegment landmark;
  std::array<LandmarkImageResult, 2> images;
  double length_m = 0;  ///< 3D length of the landmark (left frame)
};

/// Algorithm 6.1 on a stereo pair. depth_m: target depth; nullopt = triangulate.
LandmarkLearningResult learnLandmark(const cv::Mat& left, const cv::Mat& right, ImageBorder border,
                                     const StereoCalibration& calib, std::optional<double> depth_m,
                                     const LandmarkLearningParams& params = {});

}  // namespace gw
