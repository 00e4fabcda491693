#include "target/landmark.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"

namespace gw {

LandmarkFrame landmarkFrame(const LandmarkSegment& lm, const StereoCalibration& calib, CameraSide side) {
  const int c = side == CameraSide::Left ? 0 : 1;
  const CameraIntrinsics& K = calib.camera(side);
  const double Z = lm.depth_m[c];
  LandmarkFrame f;
  const cv::Point2d x1 = K.normalized(lm.p_px[c][0]), x2 = K.normalized(lm.p_px[c][1]);
  f.P1 = Z * Eigen::Vector3d(x1.x, x1.y, 1);
  f.P2 = Z * Eigen::Vector3d(x2.x, x2.y, 1);
  f.Pc = 0.5 * (f.P1 + f.P2);
  f.length_m = (f.P2 - f.P1).norm();
  if (f.length_m > 0) f.V_ln = (f.P2 - f.P1) / f.length_m;
  Eigen::Vector3d n(-f.V_ln.y(), f.V_ln.x(), 0);
  if (n.norm() > 0) n.normalize();
  Eigen::Vector3d away(0, 0, 0);  // image direction away from the finger border (v down = +Y)
  switch (lm.border) {
    case ImageBorder::Bottom:
      away = {0, -1, 0};
      break;
    case ImageBorder::Top:
      away = {0, 1, 0};
      break;
    case ImageBorder::Left:
      away = {1, 0, 0};
      break;
    case ImageBorder::Right:
      away = {-1, 0, 0};
      break;
  }
  f.V_lnn = n.dot(away) >= 0 ? n : Eigen::Vector3d(-n);
  return f;
}

LandmarkSegment landmarkFromEndEffector(const StereoCalibration& calib, double depth_m, double offset_y_m,
                                        double length_m) {
  LandmarkSegment lm;
  lm.border = ImageBorder::Bottom;
  const double z_e = depth_m - calib.left_mount.cMe().translation().z();
  const Eigen::Vector3d E[2] = {{-length_m / 2, offset_y_m, z_e}, {length_m / 2, offset_y_m, z_e}};
  for (int c = 0; c < 2; ++c) {
    const CameraSide side = c == 0 ? CameraSide::Left : CameraSide::Right;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d P = calib.mount(side).cMe() * E[i];
      const auto p = project(calib.camera(side), P);
      lm.p_px[c][i] = p ? *p : cv::Point2d(NAN, NAN);
      lm.depth_m[c] = P.z();
    }
  }
  orderEndpoints(lm);
  return lm;
}

void orderEndpoints(LandmarkSegment& lm) {
  const bool horizontal = lm.border == ImageBorder::Bottom || lm.border == ImageBorder::Top;
  for (auto& cam : lm.p_px) {
    const bool swap = horizontal ? cam[1].x < cam[0].x : cam[1].y < cam[0].y;
    if (swap) std::swap(cam[0], cam[1]);
  }
}

nlohmann::json landmarkToJson(const LandmarkSegment& lm) {
  auto pt = [](const cv::Point2d& p) { return nlohmann::json::array({p.x, p.y}); };
  nlohmann::json j;
  j["border"] = toString(lm.border);
  j["depth_m"] = {lm.depth_m[0], lm.depth_m[1]};
  j["left"] = {{"p1_px", pt(lm.p_px[0][0])}, {"p2_px", pt(lm.p_px[0][1])}};
  j["right"] = {{"p1_px", pt(lm.p_px[1][0])}, {"p2_px", pt(lm.p_px[1][1])}};
  return j;
}

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& problem) {
  throw InputError(path, "landmark." + field + ": " + problem);
}

cv::Point2d readPoint(const nlohmann::json& j, const std::string& path, const std::string& field) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(path, field, "must be [u, v] in pixels");
  const cv::Point2d p(j[0].get<double>(), j[1].get<double>());
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(path, field, "must be finite");
  return p;
}
}  // namespace

LandmarkSegment landmarkFromJson(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "", "must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "border" && it.key() != "depth_m" && it.key() != "left" && it.key() != "right")
      fail(path, it.key(), "unknown field (expected border, depth_m, left, right)");
  LandmarkSegment lm;
  if (j.contains("border")) {
    if (!j["border"].is_string()) fail(path, "border", "must be a string");
    try {
      lm.border = imageBorderFromString(j["border"].get<std::string>());
    } catch (const ParameterError& e) {
      fail(path, "border", e.what());
    }
  }
  if (!j.contains("depth_m")) fail(path, "depth_m", "missing");
  const auto& d = j["depth_m"];
  if (d.is_number()) {
    lm.depth_m = {d.get<double>(), d.get<double>()};
  } else if (d.is_array() && d.size() == 2 && d[0].is_number() && d[1].is_number()) {
    lm.depth_m = {d[0].get<double>(), d[1].get<double>()};
  } else {
    fail(path, "depth_m", "must be a number or [left, right] in metres");
  }
  for (double z : lm.depth_m)
    if (!(z > 0) || !std::isfinite(z)) fail(path, "depth_m", "must be > 0");
  const char* cams[2] = {"left", "right"};
  for (int c = 0; c < 2; ++c) {
    if (!j.contains(cams[c]) || !j[cams[c]].is_object()) fail(path, cams[c], "missing or not an object");
    const auto& o = j[cams[c]];
    for (int i = 0; i < 2; ++i) {
      const std::string key = i == 0 ? "p1_px" : "p2_px";
      if (!o.contains(key)) fail(path, std::string(cams[c]) + "." + key, "missing");
      lm.p_px[c][i] = readPoint(o[key], path, std::string(cams[c]) + "." + key);
    }
    if (cv::norm(lm.p_px[c][0] - lm.p_px[c][1]) < 1e-9) fail(path, cams[c], "the two endpoints coincide");
  }
  return lm;
}

std::optional<LandmarkSegment> loadLandmark(const std::string& calib_path) {
  const nlohmann::json j = readJsonFile(calib_path);
  if (!j.is_object() || !j.contains("landmark")) return std::nullopt;
  return landmarkFromJson(j["landmark"], calib_path);
}

void saveCalibrationWithLandmark(const StereoCalibration& calib, const LandmarkSegment& lm,
                                 const std::string& calib_path) {
  nlohmann::json j = calibrationToJson(calib);
  j["landmark"] = landmarkToJson(lm);
  writeFileAtomic(calib_path, j.dump(2) + "\n");
}

}  // namespace gw
