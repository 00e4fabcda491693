#pragma once
// The simulated stereo head: renders the left and right 8-bit gray images of
// the planar objects from the current end-effector pose (perspective
// projection, eq. 4.14-4.15, through each camera's mount, eq. 4.20).
//
// Image formation, per camera c and pixel (u, v):
//   albedo  = background_gray, then each object painted far-to-near with its
//             area coverage alpha (polygon_raster.hpp: anti-aliased, exact area)
//   I       = albedo * gain(u, v),
//   gain    = 1 + gradient_u (u - u0)/dim_u + gradient_v (v - v0)/dim_v - vignetting r^2,
//             r = distance to the image centre / half-diagonal (so r = 1 at the corners)
//   fingers = optional dark finger tips, fixed in the image (they move with the head)
//   blur    = Gaussian, blur_sigma_px (optics)
//   noise   = + N(0, noise_sigma_gray), rounded, saturated to [0, 255] (sensor)
// Noise is deterministic: frame k of seed s always gets the same pattern (a
// random window of a pre-drawn noise field chosen by cv::RNG(s, k, camera)).
#include <cstdint>
#include <vector>

#include "camera/camera_model.hpp"
#include "common/parameters.hpp"
#include "simulation/planar_object.hpp"

namespace gw {

/// Finger tips of the gripper seen by the cameras (thesis 6.3.1, 6.4.1: the fingers
/// may be observable; the landmark keeps the object off them). Each tip is a
/// width_m x length_m rectangle in the plane Z_e = tip_z_m of the end-effector
/// frame, centred at (+-opening_m/2, offset_y_m).
struct FingerSettings {
  bool visible = false;
  double opening_m = 0.08;
  double width_m = 0.015;
  double length_m = 0.04;
  double offset_y_m = 0.06;
  double tip_z_m = 0.0;
  double gray = 70.0;
};

struct RenderSettings {
  double background_gray = 200.0;  ///< 8-bit level of the empty plane
  double gradient_u = 0.0;         ///< relative gain change across the image width
  double gradient_v = 0.0;         ///< relative gain change across the image height
  double vignetting = 0.0;         ///< relative gain loss at the corners
  double blur_sigma_px = 0.0;      ///< optical blur (0 = none)
  double noise_sigma_gray = 0.0;   ///< sensor noise standard deviation, gray levels
  std::uint64_t seed = 1;
  FingerSettings fingers;

  /// Parameter names (group "simulation"): sim_background_gray, sim_gradient_u,
  /// sim_gradient_v, sim_vignetting, sim_blur_sigma_px, sim_noise_sigma_gray,
  /// sim_seed, sim_fingers_visible, sim_finger_opening_m,
  /// sim_finger_width_m, sim_finger_length_m, sim_finger_offset_y_m,
  /// sim_finger_tip_z_m, sim_finger_gray.
  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<RenderSettings>& table();
  static std::vector<ParamSpec> specs();
  static RenderSettings fromParameters(const ParameterSet& p);  ///< names absent from `p` keep their default
  /// Writes these values into `p` (which must contain specs()).
  void toParameters(ParameterSet& p) const;
};

class StereoRenderer {
 public:
  StereoRenderer(const StereoCalibration& calib, const RenderSettings& settings);

  /// The image of camera `side` when the end-effector is at wMe. `frame_index`
  /// selects the noise pattern.
  cv::Mat1b render(CameraSide side, const std::vector<PlanarObject>& objects, const Eigen::Isometry3d& wMe,
                   std::uint64_t frame_index) const;

  /// Pose of camera `side` in the world for an end-effector pose: wMc = wMe eMc.
  Eigen::Isometry3d cameraPose(CameraSide side, const Eigen::Isometry3d& wMe) const;

  const StereoCalibration& calibration() const { return calib_; }
  const RenderSettings& settings() const { return settings_; }

 private:
  struct PerCamera {
    cv::Mat1f gain;        ///< illumination gain map
    cv::Mat1b background;  ///< background_gray * gain
    std::vector<std::vector<Ring2d>> finger_rings;
    cv::Mat1b noise_pos, noise_neg;  ///< positive / negative parts of the noise field (padded)
  };
  StereoCalibration calib_;
  RenderSettings settings_;
  PerCamera cams_[2];
  static constexpr int kNoisePad = 64;
};

}  // namespace gw
