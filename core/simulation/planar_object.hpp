#pragma once
// Planar objects of the simulated world: flat shapes lying on a plane parallel
// to the image planes (thesis 6.3.1 assumes the object plane parallel to the
// image planes at the target pose; the simulator keeps the plane fixed in the
// world and lets the robot move, so with 6-d.o.f. motion it may tilt).
//
// Frames: o object frame (the shape's own coordinates, metres, origin at the
// point given when the shape was made: the area centroid for silhouettes),
// w world frame. wMo = Translation(x_m, y_m, depth_m) * Rz(yaw_rad): the
// object plane is the world plane Z_w = depth_m, its normal along +Z_w (the
// cameras look along +Z_w at the initial pose).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"
#include "common/enum_table.hpp"

namespace gw {

using Ring2d = std::vector<cv::Point2d>;  ///< closed polygon, last vertex != first, any orientation

enum class ObjectRole { Object, Distractor, Landmark };
inline constexpr auto kObjectRoleTable =
    makeEnumTable<ObjectRole>("role", {{ObjectRole::Object, "object"},
                                       {ObjectRole::Distractor, "distractor"},
                                       {ObjectRole::Landmark, "landmark"}});
constexpr const auto& enumTable(ObjectRole) { return kObjectRoleTable; }
inline const char* toString(ObjectRole r) { return enumName(r); }

struct PlanarObject {
  std::string name = "object";
  ObjectRole role = ObjectRole::Object;
  Ring2d outline_m;             ///< external contour in the object frame, metres
  std::vector<Ring2d> holes_m;  ///< internal contours (holes), metres
  double x_m = 0.0;             ///< placement of the object frame in the world
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< rotation about Z_w
  double depth_m = 0.4;  ///< Z_w of the object plane
  double gray = 40.0;    ///< albedo as an 8-bit gray level (before illumination)
  /// Optional albedo texture (8-bit gray, e.g. the photo a silhouette was segmented
  /// from); empty = uniform `gray`. Sampled bilinearly through the perspective.
  cv::Mat1b texture;
  /// Maps object-frame metres (x, y, 1) to texture pixels (u, v, 1). fromSilhouette()
  /// sets it to the silhouette image's pixel grid, so a photo of the same size fits.
  cv::Matx33d texture_from_object = cv::Matx33d::eye();

  Eigen::Isometry3d wMo() const;
  /// Area of the outline minus the holes, m^2 (shoelace).
  double area_m2() const;
  /// Area centroid in the object frame (holes subtracted), metres.
  cv::Point2d centroid_m() const;
  /// Throws ParameterError naming `where` for < 3 vertices, zero area, non-finite values, gray outside [0,
  /// 255].
  void validate(const std::string& where) const;

  /// From polygons given in metres (object frame).
  static PlanarObject polygon(std::string name, Ring2d outline_m, std::vector<Ring2d> holes_m = {});
  /// A w x h rectangle centred at the origin (the landmark template of alg. 6.1).
  static PlanarObject rectangle(std::string name, double width_m, double height_m);
  /// A circle (regular polygon with `segments` vertices).
  static PlanarObject circle(std::string name, double radius_m, int segments = 96);
  /// From a binary silhouette (non-zero = object, or zero = object when `invert`):
  /// the largest external contour and its holes, scaled so that the bounding box
  /// of all object pixels (pixel edges) is `width_m` wide (square pixels), origin
  /// at the area centroid, x along image columns, y along image rows. Traced at
  /// 2x, so the polygon lies 0.25 silhouette px inside the pixel edges; simplified
  /// with a tolerance of 0.5 silhouette px. ParameterError if there is no object pixel.
  static PlanarObject fromSilhouette(std::string name, const cv::Mat& mask, double width_m,
                                     bool invert = false);
  /// Reads the image (any format cv::imread knows; thresholded at 128) then fromSilhouette.
  /// InputError naming the file if unreadable or empty.
  static PlanarObject fromSilhouetteFile(const std::string& path, double width_m, bool invert = false);
};

/// Signed shoelace area of a ring (positive when counter-clockwise in a y-up frame).
double signedArea(const Ring2d& ring);

/// The object's rings (outline first, then holes) projected into a camera whose
/// pose in the world is wMc (P_w = wMc P_c), pixels. Perspective maps the
/// object plane to the image by a homography, so straight edges stay straight
/// and the projected polygon is exact. std::nullopt when a vertex is not in
/// front of the camera (Z_c <= 1e-6 m).
std::optional<std::vector<Ring2d>> projectObject(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                                 const CameraIntrinsics& cam);

/// The 3x3 homography taking object-frame metres (x, y, 1) to pixels (u, v, 1):
/// H = K [r1 r2 t] of cMo = wMc^-1 wMo.
Eigen::Matrix3d objectToImageHomography(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                        const CameraIntrinsics& cam);

/// Where an object lies on its plane (the placement fields of PlanarObject).
struct Placement {
  double x_m = 0, y_m = 0;  ///< world position of the object frame's origin
  double yaw_rad = 0;       ///< rotation about Z_w
};

/// The placement whose image in a camera at wMc is the object's image moved by
/// `motion` (image px -> px, a planar rigid motion such as a squeeze,
/// execution/execution.hpp): the object frame's origin o and the point o + 1 cm
/// along its x axis are projected (objectToImageHomography), moved, and mapped
/// back onto the object plane through the homography of the plane's world frame;
/// x, y = the moved origin, yaw = the direction of the moved x axis. Exact when
/// the plane is parallel to the image plane (4 d.o.f.); otherwise the origin is
/// exact and the yaw the moved axis's. std::nullopt when the plane is seen edge-on.
std::optional<Placement> placementAfterImageMotion(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                                   const CameraIntrinsics& cam,
                                                   const std::function<cv::Point2d(cv::Point2d)>& motion);

/// Area (px^2) and centroid (px) of a polygon with holes (even-odd), by shoelace.
struct PolygonMoments {
  double area = 0;
  cv::Point2d centroid;
};
PolygonMoments polygonMoments(const std::vector<Ring2d>& rings);

}  // namespace gw
