// Writing a scene file: the inverse of sceneFromJson (scene.cpp), key by key, so that
// saveScene(loadScene(f)) renders the same images as f.
#include <cmath>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/file_io.hpp"
#include "common/geometry.hpp"
#include "simulation/scene.hpp"

namespace gw {

namespace {

nlohmann::json ringJson(const Ring2d& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : r) a.push_back({p.x, p.y});
  return a;
}

/// The initial end-effector pose as position and RPY angles of eq. 4.2:
/// R = Rz(yaw) Ry(pitch) Rx(roll).
nlohmann::json poseJson(const Eigen::Isometry3d& wMe0) {
  const Eigen::Matrix3d R = wMe0.linear();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {{"x_m", wMe0.translation().x()},  {"y_m", wMe0.translation().y()},
          {"z_m", wMe0.translation().z()},  {"yaw_deg", std::atan2(R(1, 0), R(0, 0)) / kDegToRad},
          {"pitch_deg", pitch / kDegToRad}, {"roll_deg", std::atan2(R(2, 1), R(2, 2)) / kDegToRad}};
}

nlohmann::json renderJson(const RenderSettings& r) {
  return {{"background_gray", r.background_gray},
          {"gradient_u", r.gradient_u},
          {"gradient_v", r.gradient_v},
          {"vignetting", r.vignetting},
          {"blur_sigma_px", r.blur_sigma_px},
          {"noise_sigma_gray", r.noise_sigma_gray},
          {"fingers",
           {{"visible", r.fingers.visible},
            {"opening_m", r.fingers.opening_m},
            {"width_m", r.fingers.width_m},
            {"length_m", r.fingers.length_m},
            {"offset_y_m", r.fingers.offset_y_m},
            {"tip_z_m", r.fingers.tip_z_m},
            {"gray", r.fingers.gray}}}};
}

/// The landmark is written as its rectangle's size (a 4-corner outline, else 5 cm x 2 cm).
nlohmann::json landmarkJson(const PlanarObject& o) {
  const double w = o.outline_m.size() == 4 ? std::abs(o.outline_m[1].x - o.outline_m[0].x) : 0.05;
  const double h = o.outline_m.size() == 4 ? std::abs(o.outline_m[2].y - o.outline_m[1].y) : 0.02;
  return {{"width_m", w},
          {"height_m", h},
          {"x_m", o.x_m},
          {"y_m", o.y_m},
          {"yaw_deg", o.yaw_rad / kDegToRad},
          {"depth_m", o.depth_m},
          {"gray", o.gray}};
}

nlohmann::json objectJson(const PlanarObject& o) {
  nlohmann::json jo = {{"name", o.name},
                       {"role", toString(o.role)},
                       {"shape", "polygon"},
                       {"polygon_m", ringJson(o.outline_m)},
                       {"x_m", o.x_m},
                       {"y_m", o.y_m},
                       {"yaw_deg", o.yaw_rad / kDegToRad},
                       {"depth_m", o.depth_m},
                       {"gray", o.gray}};
  if (!o.holes_m.empty()) {
    jo["holes_m"] = nlohmann::json::array();
    for (const auto& h : o.holes_m) jo["holes_m"].push_back(ringJson(h));
  }
  return jo;
}

nlohmann::json motionJson(const MotionScript& m) {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& g : m.segments) {
    const Eigen::Vector3d w = g.screw.w_radps / kDegToRad;
    segs.push_back({{"duration_s", g.duration_s},
                    {"v_mps", {g.screw.v_mps.x(), g.screw.v_mps.y(), g.screw.v_mps.z()}},
                    {"w_deg_s", {w.x(), w.y(), w.z()}}});
  }
  return {{"repeat", m.repeat}, {"segments", segs}};
}

}  // namespace

nlohmann::json sceneToJson(const Scene& s) {
  nlohmann::json j;
  j["format"] = "gw-scene";
  j["version"] = kSceneFormatVersion;
  j["name"] = s.name;
  if (!s.description.empty()) j["description"] = s.description;
  j["cameras"] = calibrationToJson(s.calibration);
  j["frame_interval_s"] = s.frame_interval_s;
  j["seed"] = s.render.seed;
  j["initial_pose"] = poseJson(s.wMe0);
  j["robot"] = {{"max_linear_mps", s.robot.max_linear_mps},
                {"max_angular_deg_s", s.robot.max_angular_radps / kDegToRad},
                {"watchdog_timeout_s", s.robot.watchdog_timeout_s},
                {"dof", s.robot.four_dof ? 4 : 6}};
  j["render"] = renderJson(s.render);
  j["objects"] = nlohmann::json::array();
  for (const auto& o : s.objects) {
    if (o.role == ObjectRole::Landmark)
      j["landmark"] = landmarkJson(o);
    else
      j["objects"].push_back(objectJson(o));
  }
  if (!s.motion.empty()) j["motion"] = motionJson(s.motion);
  return j;
}

void saveScene(const Scene& scene, const std::string& path) {
  writeFileAtomic(path, sceneToJson(scene).dump(2) + "\n");
}

}  // namespace gw
