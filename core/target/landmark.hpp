#pragma once
// The landmark segment of thesis 6.4.1 (fig. 6.1).
//
// The model stores what the target generator is given (thesis 6.4.1): the image
// endpoints p_ln1, p_ln2 in each camera, plus the target depth and the image
// border nearest to the fingers (which fixes the free-space side). The 3D
// description in each camera frame c is recovered with that camera's parameters:
//   P_ln_i^c = Z^c (x_i, y_i, 1),  (x, y) normalized coords of p_ln_i (eq. 6.3-6.4)
//   P_lnc^c  = (P_ln1^c + P_ln2^c) / 2,   d_ln12 = |P_ln2^c - P_ln1^c|
//   V_ln^c   = (P_ln2^c - P_ln1^c) / d_ln12
//   V_lnn^c  = unit vector in the landmark plane (Z component 0), normal to V_ln^c,
//              pointing AWAY from the finger border (towards the free-space subplane).
// Endpoint order (decision): p_ln1 is the endpoint with the smaller u for a top or
// bottom border, the smaller v for a left or right border, in both images.
//
// Stored as the "landmark" section of the calibration JSON (camera/calibration_io.hpp):
//   "landmark": { "border": "bottom", "depth_m": [0.30, 0.30],
//                 "left":  { "p1_px": [u, v], "p2_px": [u, v] },
//                 "right": { "p1_px": [u, v], "p2_px": [u, v] } }
#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "common/enum_table.hpp"

namespace gw {

enum class ImageBorder { Bottom, Top, Left, Right };
inline constexpr auto kImageBorderTable =
    makeEnumTable<ImageBorder>("border", {{ImageBorder::Bottom, "bottom"},
                                          {ImageBorder::Top, "top"},
                                          {ImageBorder::Left, "left"},
                                          {ImageBorder::Right, "right"}});
constexpr const auto& enumTable(ImageBorder) { return kImageBorderTable; }
inline const char* toString(ImageBorder b) { return enumName(b); }
/// Inverse of toString(); throws ParameterError naming the accepted values.
inline ImageBorder imageBorderFromString(const std::string& s) { return parseEnum<ImageBorder>(s); }

struct LandmarkSegment {
  ImageBorder border = ImageBorder::Bottom;                 ///< image border nearest to the fingers
  std::array<double, 2> depth_m{0.3, 0.3};                  ///< target depth Z in [left, right] camera frame
  std::array<std::array<cv::Point2d, 2>, 2> p_px{};         ///< [camera][endpoint] image endpoints
  bool operator==(const LandmarkSegment&) const = default;  ///< every field exactly equal
};

/// The 3D description of fig. 6.1 in one camera frame (metres).
struct LandmarkFrame {
  Eigen::Vector3d P1{0, 0, 0}, P2{0, 0, 0}, Pc{0, 0, 0};
  double length_m = 0;              ///< d_ln12
  Eigen::Vector3d V_ln{1, 0, 0};    ///< direction P1 -> P2
  Eigen::Vector3d V_lnn{0, -1, 0};  ///< normal towards free space
};

/// The 3D landmark in camera `side` (see the formulas above).
LandmarkFrame landmarkFrame(const LandmarkSegment& lm, const StereoCalibration& calib, CameraSide side);

/// A landmark defined in the end-effector frame (decision, used when no landmark was
/// learned or loaded, e.g. for simulated scenes): the segment from (-length/2, offset_y, z)
/// to (+length/2, offset_y, z) of the e frame, z chosen so that the LEFT camera sees it
/// at depth depth_m, projected into both cameras (so the two images agree).
/// Bottom border (offset_y > 0 lies towards the bottom of the images).
LandmarkSegment landmarkFromEndEffector(const StereoCalibration& calib, double depth_m, double offset_y_m,
                                        double length_m);

/// Puts p1/p2 of each camera in the documented order.
void orderEndpoints(LandmarkSegment& lm);

nlohmann::json landmarkToJson(const LandmarkSegment& lm);
/// InputError(path, "landmark.<field>: <problem>") on bad content.
LandmarkSegment landmarkFromJson(const nlohmann::json& j, const std::string& path);

/// Reads the "landmark" section of a calibration JSON file; nullopt if the file has none.
std::optional<LandmarkSegment> loadLandmark(const std::string& calib_path);
/// Writes calibration + landmark atomically to `calib_path` (JSON), replacing the file.
void saveCalibrationWithLandmark(const StereoCalibration& calib, const LandmarkSegment& lm,
                                 const std::string& calib_path);

}  // namespace gw
