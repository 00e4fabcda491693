#include "simulation/planar_object.hpp"

#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/image_file.hpp"

namespace gw {

double signedArea(const Ring2d& r) {
  double a = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const cv::Point2d& p = r[i];
    const cv::Point2d& q = r[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

namespace {
// Area and first moments of one ring with its orientation made positive, times sign.
void accumulate(const Ring2d& r, double sign, double& area, double& mx, double& my) {
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const cv::Point2d& p = r[i];
    const cv::Point2d& q = r[(i + 1) % n];
    const double c = p.x * q.y - q.x * p.y;
    a += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  const double s = a < 0 ? -1.0 : 1.0;  // make this ring positive
  area += sign * s * 0.5 * a;
  mx += sign * s * cx / 6.0;
  my += sign * s * cy / 6.0;
}
}  // namespace

PolygonMoments polygonMoments(const std::vector<Ring2d>& rings) {
  double area = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < rings.size(); ++i) accumulate(rings[i], i == 0 ? 1.0 : -1.0, area, mx, my);
  PolygonMoments m;
  m.area = area;
  if (std::abs(area) > 0) m.centroid = cv::Point2d(mx / area, my / area);
  return m;
}

Eigen::Isometry3d PlanarObject::wMo() const { return poseXyzYaw(x_m, y_m, depth_m, yaw_rad); }

double PlanarObject::area_m2() const {
  std::vector<Ring2d> rings{outline_m};
  rings.insert(rings.end(), holes_m.begin(), holes_m.end());
  return polygonMoments(rings).area;
}

cv::Point2d PlanarObject::centroid_m() const {
  std::vector<Ring2d> rings{outline_m};
  rings.insert(rings.end(), holes_m.begin(), holes_m.end());
  return polygonMoments(rings).centroid;
}

void PlanarObject::validate(const std::string& where) const {
  auto fail = [&](const std::string& what) { throw ParameterError(where + ": " + what); };
  auto checkRing = [&](const Ring2d& r, const std::string& name) {
    if (r.size() < 3) fail(name + " needs at least 3 vertices (got " + std::to_string(r.size()) + ")");
    for (const auto& p : r)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail(name + " has a non-finite vertex");
    if (std::abs(signedArea(r)) < 1e-12) fail(name + " has zero area");
  };
  checkRing(outline_m, "outline");
  for (std::size_t i = 0; i < holes_m.size(); ++i) checkRing(holes_m[i], "hole " + std::to_string(i));
  if (!(area_m2() > 0)) fail("holes cover the whole outline");
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad)) fail("placement must be finite");
  if (!std::isfinite(depth_m)) fail("depth_m must be finite");
  if (!(gray >= 0 && gray <= 255)) fail("gray must be in [0, 255]");
}

PlanarObject PlanarObject::polygon(std::string name, Ring2d outline_m, std::vector<Ring2d> holes_m) {
  PlanarObject o;
  o.name = std::move(name);
  o.outline_m = std::move(outline_m);
  o.holes_m = std::move(holes_m);
  return o;
}

PlanarObject PlanarObject::rectangle(std::string name, double w, double h) {
  return polygon(std::move(name), {{-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}});
}

PlanarObject PlanarObject::circle(std::string name, double r, int segments) {
  Ring2d ring;
  segments = std::max(segments, 8);
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * CV_PI * i / segments;
    ring.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return polygon(std::move(name), std::move(ring));
}

PlanarObject PlanarObject::fromSilhouette(std::string name, const cv::Mat& mask_in, double width_m,
                                          bool invert) {
  if (mask_in.empty()) throw ParameterError(name + ": empty silhouette image");
  if (!(width_m > 0) || !std::isfinite(width_m)) throw ParameterError(name + ": width_m must be > 0");
  cv::Mat gray;
  if (mask_in.channels() > 1)
    cv::cvtColor(mask_in, gray, cv::COLOR_BGR2GRAY);
  else
    gray = mask_in;
  if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U);
  cv::Mat1b bin;
  cv::threshold(gray, bin, 127, 255, invert ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  // Trace at twice the resolution: the contour through the centres of the
  // boundary pixels then lies 0.25 silhouette px inside the pixel edges (0.5 at 1x).
  const cv::Rect region = cv::boundingRect(bin);
  if (region.area() == 0) throw ParameterError(name + ": the silhouette has no object pixel");
  cv::Mat1b up;
  cv::resize(bin, up, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
  cv::copyMakeBorder(up, up, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);  // contours never touch the border
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(up, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int best = -1;
  double best_area = 0;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole
    const double a = cv::contourArea(contours[i]);
    if (best < 0 || a > best_area) best = static_cast<int>(i), best_area = a;
  }
  if (best < 0) throw ParameterError(name + ": the silhouette has no object pixel");
  const double scale = width_m / region.width;  // metres per silhouette pixel (pixel-edge bounding box)
  auto toRing = [&](const std::vector<cv::Point>& c) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(c, simple, 1.0, true);  // 0.5 silhouette px
    if (simple.size() < 3) simple = c;
    Ring2d r;
    r.reserve(simple.size());
    // Upsampled pixel (X, Y) with the 1-px pad is centred at original ((X - 1 + 0.5) / 2 - 0.5).
    for (const auto& p : simple)
      r.emplace_back(((p.x - 0.5) / 2.0 - 0.5) * scale, ((p.y - 0.5) / 2.0 - 0.5) * scale);
    return r;
  };
  PlanarObject o;
  o.name = std::move(name);
  o.outline_m = toRing(contours[best]);
  for (int h = hierarchy[best][2]; h >= 0; h = hierarchy[h][0])
    if (contours[h].size() >= 3 && cv::contourArea(contours[h]) >= 4.0)
      o.holes_m.push_back(toRing(contours[h]));
  const cv::Point2d c = o.centroid_m();
  o.texture_from_object = cv::Matx33d(1 / scale, 0, c.x / scale, 0, 1 / scale, c.y / scale, 0, 0, 1);
  for (auto& p : o.outline_m) p -= c;
  for (auto& r : o.holes_m)
    for (auto& p : r) p -= c;
  return o;
}

PlanarObject PlanarObject::fromSilhouetteFile(const std::string& path, double width_m, bool invert) {
  const cv::Mat img = readImageFile(path, ImageReadMode::Gray8);  // InputError naming the file
  try {
    return fromSilhouette(path, img, width_m, invert);
  } catch (const ParameterError& e) {
    throw InputError(path, e.what());
  }
}

Eigen::Matrix3d objectToImageHomography(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                        const CameraIntrinsics& cam) {
  const Eigen::Isometry3d cMo = wMc.inverse() * obj.wMo();
  Eigen::Matrix3d M;
  M.col(0) = cMo.linear().col(0);
  M.col(1) = cMo.linear().col(1);
  M.col(2) = cMo.translation();
  return cam.K() * M;
}

std::optional<Placement> placementAfterImageMotion(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                                   const CameraIntrinsics& cam,
                                                   const std::function<cv::Point2d(cv::Point2d)>& motion) {
  const Eigen::Matrix3d H = objectToImageHomography(obj, wMc, cam);
  PlanarObject plane = obj;  // the plane's world frame: the object at the world origin, unrotated
  plane.x_m = plane.y_m = plane.yaw_rad = 0;
  const Eigen::Matrix3d G = objectToImageHomography(plane, wMc, cam);
  if (std::abs(G.determinant()) < 1e-15) return std::nullopt;
  const Eigen::Matrix3d Ginv = G.inverse();
  std::optional<cv::Point2d> w[2];
  const double axis_m = 0.01;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector3d q = H * Eigen::Vector3d(k * axis_m, 0, 1);
    if (std::abs(q.z()) < 1e-12) return std::nullopt;
    const cv::Point2d moved = motion(cv::Point2d(q.x() / q.z(), q.y() / q.z()));
    const Eigen::Vector3d b = Ginv * Eigen::Vector3d(moved.x, moved.y, 1);
    if (std::abs(b.z()) < 1e-15) return std::nullopt;
    w[k] = cv::Point2d(b.x() / b.z(), b.y() / b.z());
  }
  const cv::Point2d d = *w[1] - *w[0];
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || std::hypot(d.x, d.y) < 1e-12) return std::nullopt;
  return Placement{w[0]->x, w[0]->y, std::atan2(d.y, d.x)};
}

std::optional<std::vector<Ring2d>> projectObject(const PlanarObject& obj, const Eigen::Isometry3d& wMc,
                                                 const CameraIntrinsics& cam) {
  const Eigen::Isometry3d cMo = wMc.inverse() * obj.wMo();
  std::vector<Ring2d> out;
  out.reserve(1 + obj.holes_m.size());
  auto projectRing = [&](const Ring2d& r) -> bool {
    Ring2d img;
    img.reserve(r.size());
    for (const auto& p : r) {
      const Eigen::Vector3d P = cMo * Eigen::Vector3d(p.x, p.y, 0.0);
      if (!(P.z() > 1e-6)) return false;
      auto q = project(cam, P);
      if (!q) return false;
      img.push_back(*q);
    }
    out.push_back(std::move(img));
    return true;
  };
  if (!projectRing(obj.outline_m)) return std::nullopt;
  for (const auto& h : obj.holes_m)
    if (!projectRing(h)) return std::nullopt;
  return out;
}

}  // namespace gw
