#pragma once
// Calibration files of the stereo head (thesis 4.1: "rough estimations of the
// calibration data ... from the documentation and simple manual measurements").
//
// ## JSON (extension .json), format "gw-stereo-calibration", version 1
//   {
//     "format": "gw-stereo-calibration", "version": 1,
//     "baseline_m": 0.12,                       // b_{l,r}, table 4.2
//     "left": {
//       "intrinsics": {                         // table 4.1 + 4.3
//         "u0_px": 319.5, "v0_px": 239.5, "f_m": 0.006, "ku": 1, "kv": 1,
//         "du_m": 7.5e-6, "dv_m": 7.5e-6, "width_px": 640, "height_px": 480 },
//       // or instead of "intrinsics":  "camera_matrix": [[fx,0,u0],[0,fy,v0],[0,0,1]],
//       //   "width_px": 640, "height_px": 480, optional "pixel_size_m": 7.5e-6
//       "mount": { "tx_m": 0.06, "ty_m": 0, "tz_m": 0.1, "alpha_rad": 0 }   // ^cT_e, eq. 4.20
//     },
//     "right": { ... }
//   }
// Optional: "description" (text), "landmark" (the landmark segment, read by
// target/landmark.hpp; ignored here), "setback_m" (see below).
// A missing "mount" gets the symmetric one (optical centres at -+b/2 along X,
// setback_m (default 0) behind the end-effector: StereoCalibration::symmetric).
// "right" may be omitted: then the right camera equals the left one.
//
// ## YAML / XML (extensions .yml .yaml .xml) through cv::FileStorage
// Keys (OpenCV naming so existing calibration files can be reused):
//   image_width, image_height                     (ints, pixels)
//   camera_matrix                                 (3x3, both cameras) or
//   left_camera_matrix / right_camera_matrix      (3x3 each; M1 / M2 also accepted)
//   baseline_m                                    (metres; or T: 3x1 translation, metres, |T| used)
//   pixel_size_m                                  (optional, default 7.5e-6)
//   left_mount / right_mount                      (optional 4x1 [tx_m, ty_m, tz_m, alpha_rad])
//   distortion_coefficients / D1 / D2             (read, ignored with a warning when non-zero:
//                                                  the model of 4.1.1 neglects distortion)
//   format_version                                (optional int, must be 1)
//
// Every problem throws InputError(path, "<field>: <problem>").
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.hpp"

namespace gw {

inline constexpr int kCalibrationFormatVersion = 1;

struct CalibrationFile {
  StereoCalibration calibration;
  std::vector<std::string> warnings;  ///< e.g. "distortion_coefficients ignored"
};

/// Reads a .json / .yml / .yaml / .xml calibration file (format above) and validates it.
CalibrationFile readCalibrationFile(const std::string& path);
/// readCalibrationFile(path).calibration.
StereoCalibration loadCalibration(const std::string& path);
/// Writes JSON (for .json) or YAML/XML (cv::FileStorage) atomically. InputError on failure.
void saveCalibration(const StereoCalibration& calib, const std::string& path);

/// The JSON object described above (with "format" and "version").
nlohmann::json calibrationToJson(const StereoCalibration& calib);
/// Parses a calibration JSON object (as embedded in scene files); `path` and
/// `field` prefix the messages ("scene.json: cameras.left.intrinsics.f_m: must be > 0").
StereoCalibration calibrationFromJson(const nlohmann::json& j, const std::string& path,
                                      const std::string& field = "");

}  // namespace gw
