#include "simulation/scene.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "camera/json_fields.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/geometry.hpp"
#include "common/image_file.hpp"

namespace gw {

namespace {

std::string resolve(const std::string& scene_path, const std::string& rel) {
  std::filesystem::path p(rel);
  if (p.is_absolute() || scene_path.empty()) return rel;
  return (std::filesystem::path(scene_path).parent_path() / p).string();
}

Ring2d ringFrom(const JsonFields& f, const std::string& key, const nlohmann::json& arr) {
  if (!arr.is_array() || arr.size() < 3) f.fail(key, "must be an array of at least 3 [x, y] points");
  Ring2d r;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const auto& p = arr[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      f.fail(key + "[" + std::to_string(i) + "]", "must be a point [x_m, y_m]");
    r.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  return r;
}

VelocityScrew screwFrom(const JsonFields& f) {
  VelocityScrew s;
  if (f.has("v_mps")) {
    auto v = f.numbers("v_mps", 3);
    s.v_mps = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (f.has("w_deg_s")) {
    auto w = f.numbers("w_deg_s", 3);
    s.w_radps = Eigen::Vector3d(w[0], w[1], w[2]) * kDegToRad;
  }
  return s;
}

PlanarObject objectFrom(const JsonFields& f, const std::string& scene_path) {
  f.rejectUnknown({"name", "role", "shape", "polygon_m", "holes_m", "width_m", "height_m", "radius_m", "file",
                   "invert", "texture_file", "hole_circles", "x_m", "y_m", "yaw_deg", "depth_m", "gray"});
  const std::string name = f.text("name", "object");
  const std::string shape = f.text("shape", f.has("polygon_m") ? "polygon" : "");
  PlanarObject o;
  if (shape == "polygon") {
    Ring2d outline = ringFrom(f, "polygon_m", f.raw("polygon_m"));
    std::vector<Ring2d> holes;
    if (f.has("holes_m")) {
      const auto& hs = f.array("holes_m");
      for (std::size_t i = 0; i < hs.size(); ++i)
        holes.push_back(ringFrom(f, "holes_m[" + std::to_string(i) + "]", hs[i]));
    }
    o = PlanarObject::polygon(name, std::move(outline), std::move(holes));
  } else if (shape == "rectangle") {
    o = PlanarObject::rectangle(name, f.numberIn("width_m", 1e-6, 100), f.numberIn("height_m", 1e-6, 100));
  } else if (shape == "circle") {
    o = PlanarObject::circle(name, f.numberIn("radius_m", 1e-6, 100));
  } else if (shape == "silhouette") {
    const std::string file = resolve(scene_path, f.text("file"));
    try {
      o = PlanarObject::fromSilhouetteFile(file, f.numberIn("width_m", 1e-6, 100), f.flag("invert", false));
    } catch (const InputError& e) {
      f.fail("file", e.what());
    }
    o.name = name;
    if (f.has("texture_file")) {
      const std::string tex = resolve(scene_path, f.text("texture_file"));
      cv::Mat t, mask;
      try {
        t = readImageFile(tex, ImageReadMode::Gray8);
        mask = readImageFile(file, ImageReadMode::Gray8);
      } catch (const InputError& e) {
        f.fail("texture_file", e.what());
      }
      if (t.size() != mask.size())
        f.fail("texture_file", "must have the size of the silhouette image (" + std::to_string(mask.cols) +
                                   "x" + std::to_string(mask.rows) + ")");
      o.texture = t;
    }
  } else {
    f.fail("shape", shape.empty()
                        ? "missing (polygon, rectangle, circle or silhouette)"
                        : "unknown shape \"" + shape + "\" (polygon, rectangle, circle or silhouette)");
  }
  if (shape != "silhouette" && f.has("texture_file"))
    f.fail("texture_file", "only for \"shape\": \"silhouette\"");
  if (f.has("hole_circles")) {
    const auto& hc = f.array("hole_circles");
    for (std::size_t i = 0; i < hc.size(); ++i) {
      const JsonFields h = f.element("hole_circles", i);
      h.rejectUnknown({"x_m", "y_m", "radius_m"});
      PlanarObject c = PlanarObject::circle("hole", h.numberIn("radius_m", 1e-6, 100));
      const cv::Point2d off(h.number("x_m", 0.0), h.number("y_m", 0.0));
      for (auto& p : c.outline_m) p += off;
      o.holes_m.push_back(c.outline_m);
    }
  }
  const std::string role = f.text("role", "object");
  if (!kObjectRoleTable.tryParse(role, o.role) || o.role == ObjectRole::Landmark)
    f.fail("role", "must be \"object\" or \"distractor\" (got \"" + role + "\")");
  o.x_m = f.number("x_m", 0.0);
  o.y_m = f.number("y_m", 0.0);
  o.yaw_rad = f.number("yaw_deg", 0.0) * kDegToRad;
  o.depth_m = f.numberIn("depth_m", 0.4, 1e-3, 1000);
  o.gray = f.numberIn("gray", 40.0, 0, 255);
  try {
    o.validate(name);
  } catch (const ParameterError& e) {
    f.fail("polygon_m", e.what());
  }
  return o;
}

RenderSettings renderFrom(const JsonFields& f) {
  f.rejectUnknown({"background_gray", "gradient_u", "gradient_v", "vignetting", "blur_sigma_px",
                   "noise_sigma_gray", "fingers"});
  RenderSettings r;
  r.background_gray = f.numberIn("background_gray", r.background_gray, 0, 255);
  r.gradient_u = f.numberIn("gradient_u", r.gradient_u, -2, 2);
  r.gradient_v = f.numberIn("gradient_v", r.gradient_v, -2, 2);
  r.vignetting = f.numberIn("vignetting", r.vignetting, 0, 1);
  r.blur_sigma_px = f.numberIn("blur_sigma_px", r.blur_sigma_px, 0, 20);
  r.noise_sigma_gray = f.numberIn("noise_sigma_gray", r.noise_sigma_gray, 0, 100);
  if (f.has("fingers")) {
    const JsonFields g = f.object("fingers");
    g.rejectUnknown({"visible", "opening_m", "width_m", "length_m", "offset_y_m", "tip_z_m", "gray"});
    FingerSettings& s = r.fingers;
    s.visible = g.flag("visible", true);
    s.opening_m = g.numberIn("opening_m", s.opening_m, 0, 1);
    s.width_m = g.numberIn("width_m", s.width_m, 1e-4, 1);
    s.length_m = g.numberIn("length_m", s.length_m, 1e-4, 1);
    s.offset_y_m = g.numberIn("offset_y_m", s.offset_y_m, -1, 1);
    s.tip_z_m = g.numberIn("tip_z_m", s.tip_z_m, -1, 1);
    s.gray = g.numberIn("gray", s.gray, 0, 255);
  }
  return r;
}

Eigen::Isometry3d poseFrom(const JsonFields& p) {
  p.rejectUnknown({"x_m", "y_m", "z_m", "yaw_deg", "roll_deg", "pitch_deg"});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(p.number("yaw_deg", 0) * kDegToRad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(p.number("pitch_deg", 0) * kDegToRad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p.number("roll_deg", 0) * kDegToRad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.number("x_m", 0), p.number("y_m", 0), p.number("z_m", 0));
  return T;
}

/// Overrides the fields of `robot` that `r` gives.
void robotFrom(const JsonFields& r, RobotLimits& robot) {
  r.rejectUnknown({"max_linear_mps", "max_angular_deg_s", "watchdog_timeout_s", "dof"});
  robot.max_linear_mps = r.numberIn("max_linear_mps", robot.max_linear_mps, 0, 100);
  robot.max_angular_radps =
      r.numberIn("max_angular_deg_s", robot.max_angular_radps / kDegToRad, 0, 100000) * kDegToRad;
  robot.watchdog_timeout_s = r.numberIn("watchdog_timeout_s", robot.watchdog_timeout_s, 0, 3600);
  const int dof = r.integer("dof", 4, 4, 6);
  if (dof != 4 && dof != 6) r.fail("dof", "must be 4 or 6");
  robot.four_dof = dof == 4;
}

PlanarObject landmarkFrom(const JsonFields& l) {
  l.rejectUnknown({"width_m", "height_m", "x_m", "y_m", "yaw_deg", "depth_m", "gray"});
  PlanarObject o = PlanarObject::rectangle("landmark", l.numberIn("width_m", 1e-6, 100),
                                           l.numberIn("height_m", 1e-6, 100));
  o.role = ObjectRole::Landmark;
  o.x_m = l.number("x_m", 0);
  o.y_m = l.number("y_m", 0);
  o.yaw_rad = l.number("yaw_deg", 0) * kDegToRad;
  o.depth_m = l.numberIn("depth_m", 0.4, 1e-3, 1000);
  o.gray = l.numberIn("gray", 30, 0, 255);
  return o;
}

MotionScript motionFrom(const JsonFields& m) {
  MotionScript motion;
  if (m.has("segments")) {
    m.rejectUnknown({"repeat", "segments"});
    motion.repeat = m.flag("repeat", false);
    const auto& segs = m.array("segments");
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const JsonFields g = m.element("segments", i);
      g.rejectUnknown({"duration_s", "v_mps", "w_deg_s"});
      motion.segments.push_back({g.numberIn("duration_s", 1e-6, 1e6), screwFrom(g)});
    }
  } else {
    m.rejectUnknown({"v_mps", "w_deg_s"});
    motion.segments.push_back({1e9, screwFrom(m)});
  }
  return motion;
}

}  // namespace

double MotionScript::duration_s() const {
  double d = 0;
  for (const auto& s : segments) d += s.duration_s;
  return d;
}

VelocityScrew MotionScript::at(double t) const {
  if (segments.empty()) return {};
  const double total = duration_s();
  if (repeat && total > 0) t = std::fmod(std::max(0.0, t), total);
  double start = 0;
  for (const auto& s : segments) {
    if (t < start + s.duration_s) return s.screw;
    start += s.duration_s;
  }
  return {};
}

const PlanarObject* Scene::target() const {
  for (const auto& o : objects)
    if (o.role == ObjectRole::Object) return &o;
  return nullptr;
}

const PlanarObject* Scene::landmark() const {
  for (const auto& o : objects)
    if (o.role == ObjectRole::Landmark) return &o;
  return nullptr;
}

Scene sceneFromJson(const nlohmann::json& j, const std::string& path) {
  const JsonFields root(j, path);
  root.rejectUnknown({"format", "version", "name", "description", "cameras", "calibration_file",
                      "frame_interval_s", "seed", "initial_pose", "robot", "render", "objects", "landmark",
                      "motion"});
  if (root.text("format", "gw-scene") != "gw-scene")
    root.fail("format", "expected \"gw-scene\" (got \"" + root.text("format") + "\")");
  const int version = root.integer("version", 1, 0, 1000000);
  if (version != kSceneFormatVersion)
    root.fail("version", "unsupported version " + std::to_string(version) + " (this build reads version 1)");
  Scene s;
  s.path = path;
  s.name = root.text("name", std::filesystem::path(path).stem().string());
  s.description = root.text("description", "");
  if (root.has("cameras") && root.has("calibration_file"))
    root.fail("calibration_file", "give either \"cameras\" or \"calibration_file\", not both");
  if (root.has("cameras")) {
    s.calibration = calibrationFromJson(root.raw("cameras"), path, "cameras");
  } else if (root.has("calibration_file")) {
    const std::string file = resolve(path, root.text("calibration_file"));
    try {
      s.calibration = loadCalibration(file);
    } catch (const InputError& e) {
      root.fail("calibration_file", e.what());
    }
  } else {
    root.fail("cameras", "missing required field (or give \"calibration_file\")");
  }
  s.frame_interval_s = root.numberIn("frame_interval_s", 0.04, 1e-4, 10);
  if (root.has("initial_pose")) s.wMe0 = poseFrom(root.object("initial_pose"));
  if (root.has("robot")) robotFrom(root.object("robot"), s.robot);
  if (root.has("render")) s.render = renderFrom(root.object("render"));
  s.render.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, 2147483647));
  if (!root.has("objects") && !root.has("landmark")) root.fail("objects", "missing required field");
  if (root.has("objects")) {
    const auto& objs = root.array("objects");
    if (objs.empty() && !root.has("landmark"))
      root.fail("objects", "must contain at least one object (or give a landmark)");
    for (std::size_t i = 0; i < objs.size(); ++i)
      s.objects.push_back(objectFrom(root.element("objects", i), path));
  }
  if (root.has("landmark")) s.objects.push_back(landmarkFrom(root.object("landmark")));
  if (root.has("motion")) s.motion = motionFrom(root.object("motion"));
  try {
    s.calibration.validate("cameras");
  } catch (const ParameterError& e) {
    throw InputError(path, e.what());
  }
  return s;
}

Scene loadScene(const std::string& path) { return sceneFromJson(readJsonFile(path), path); }

Ring2d builtinWrenchOutline() {
  // Open-end wrench: a handle with a head at each end (metres, object frame).
  return {{-0.075, -0.008}, {0.045, -0.008}, {0.052, -0.018}, {0.068, -0.020}, {0.080, -0.008},
          {0.066, -0.006},  {0.066, 0.006},  {0.080, 0.008},  {0.068, 0.020},  {0.052, 0.018},
          {0.045, 0.008},   {-0.075, 0.008}, {-0.085, 0.014}, {-0.095, 0.0},   {-0.085, -0.014}};
}

Scene builtinScene() {
  Scene s;
  s.name = "builtin-wrench";
  s.description = "built-in scene: a wrench-like flat tool 0.45 m in front of the cameras";
  s.calibration = StereoCalibration::symmetric(CameraIntrinsics::ideal({640, 480}, 800.0), 0.12, 0.10);
  s.objects.push_back(PlanarObject::polygon("wrench", builtinWrenchOutline()));
  s.objects.back().depth_m = 0.45;
  s.render.background_gray = 200;
  s.render.noise_sigma_gray = 2.0;
  s.render.blur_sigma_px = 0.6;
  s.render.gradient_u = 0.1;
  s.render.vignetting = 0.08;
  return s;
}

}  // namespace gw
