#pragma once
// Scene files of the simulated world (samples/scenes/*.json).
//
// Format "gw-scene", version 1 (unknown fields are refused, so typos are caught):
//   {
//     "format": "gw-scene", "version": 1,
//     "name": "wrench", "description": "a flat tool on a light table",
//     "cameras": { ...a calibration object, see camera/calibration_io.hpp... },
//         or "calibration_file": "head.yml"  (relative to the scene file)
//     "frame_interval_s": 0.04,             // simulated time between frames (dt)
//     "seed": 7,                            // sensor noise seed
//     "initial_pose": {"x_m": 0, "y_m": 0, "z_m": 0, "yaw_deg": 0,
//                      "roll_deg": 0, "pitch_deg": 0},      // wMe at t = 0, RPY (eq. 4.2)
//     "robot": {"max_linear_mps": 0.2, "max_angular_deg_s": 45,
//               "watchdog_timeout_s": 0.5, "dof": 4},
//     "render": {"background_gray": 200, "gradient_u": 0.1, "gradient_v": 0,
//                "vignetting": 0.1, "blur_sigma_px": 0.7, "noise_sigma_gray": 2,
//                "fingers": {"visible": false, "opening_m": 0.08, "width_m": 0.015,
//                            "length_m": 0.04, "offset_y_m": 0.06, "tip_z_m": 0, "gray": 70}},
//     "objects": [                           // first = the object to grasp, others distractors
//       {"name": "wrench", "role": "object",  // or "distractor"
//        "shape": "polygon", "polygon_m": [[x, y], ...], "holes_m": [[[x, y], ...], ...],
//        //   "shape": "rectangle", "width_m": w, "height_m": h
//        //   "shape": "circle", "radius_m": r
//        //   "shape": "silhouette", "file": "x.png" (relative), "width_m": w, "invert": false,
//        //      optional "texture_file": "photo.png" (same size; the object's albedo, e.g. the
//        //      photo the silhouette was segmented from; saveScene() writes the polygon only)
//        "hole_circles": [{"x_m": 0, "y_m": 0, "radius_m": 0.01}],   // any shape
//        "x_m": 0, "y_m": 0, "yaw_deg": 0, "depth_m": 0.45, "gray": 40}
//     ],
//     "landmark": {"width_m": 0.08, "height_m": 0.03, "x_m": 0, "y_m": 0.05,
//                  "yaw_deg": 0, "depth_m": 0.45, "gray": 30},   // rectangular template (alg. 6.1)
//     "motion": {"repeat": false, "segments": [               // scripted velocity screw
//        {"duration_s": 1.0, "v_mps": [0.01, 0, 0], "w_deg_s": [0, 0, 5]}]}
//         or "motion": {"v_mps": [...], "w_deg_s": [...]}     // constant
//   }
// World frame: the cameras look along +Z_w at the initial pose; object planes
// are Z_w = depth_m (planar_object.hpp). Every problem throws
// InputError(scene file, "objects[1].depth_m: must be in ...").
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "camera/camera_model.hpp"
#include "simulation/planar_object.hpp"
#include "simulation/robot.hpp"
#include "simulation/stereo_renderer.hpp"

namespace gw {

inline constexpr int kSceneFormatVersion = 1;

struct ScriptSegment {
  double duration_s = 1.0;
  VelocityScrew screw;  ///< in the end-effector frame
};

/// A constant or piecewise-constant velocity screw over time.
struct MotionScript {
  std::vector<ScriptSegment> segments;
  bool repeat = false;  ///< loop the segments; otherwise zero velocity after the last

  bool empty() const { return segments.empty(); }
  double duration_s() const;
  /// The screw at time t (t >= 0).
  VelocityScrew at(double t_s) const;
};

struct Scene {
  std::string name = "scene";
  std::string description;
  std::string path;  ///< file it was loaded from ("" if built in code)
  StereoCalibration calibration;
  std::vector<PlanarObject> objects;  ///< including the landmark, if any (role Landmark)
  Eigen::Isometry3d wMe0 = Eigen::Isometry3d::Identity();
  RobotLimits robot;
  RenderSettings render;
  double frame_interval_s = 0.04;
  MotionScript motion;

  /// The object to grasp (first with role Object), or nullptr.
  const PlanarObject* target() const;
  const PlanarObject* landmark() const;
};

/// Loads and validates a scene file.
Scene loadScene(const std::string& path);
/// Parses a scene object; `path` names the file in messages and anchors relative paths.
Scene sceneFromJson(const nlohmann::json& j, const std::string& path);
/// The scene as JSON (all objects written as polygons, so silhouettes are embedded).
nlohmann::json sceneToJson(const Scene& scene);
/// Writes sceneToJson() atomically.
void saveScene(const Scene& scene, const std::string& path);

/// A built-in scene (a wrench-like tool, 640x480 head) for when no file is given.
/// The outline of the built-in scene's open-end wrench, 0.175 m long (object frame, metres).
Ring2d builtinWrenchOutline();
Scene builtinScene();

}  // namespace gw
