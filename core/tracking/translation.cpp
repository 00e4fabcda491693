#include "tracking/translation.hpp"

#include <sstream>

#include "tracking/contour_geometry.hpp"

namespace gw {

GraspPoints GraspPoints::at(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2) {
  GraspPoints g;
  g.p1 = p1;
  g.p2 = p2;
  g.p1_px = obj.point(p1);
  g.p2_px = obj.point(p2);
  return g;
}

TranslationResult TranslationResult::failure(TranslationFailure f, std::string message,
                                             TranslationDiagnostics d) {
  TranslationResult r;
  r.ok = false;
  r.reason = f;
  r.message = std::string(name(f)) + ": " + message;
  r.diagnostics = std::move(d);
  return r;
}

bool snapToContour(const ObjectDescription& target, cv::Point2d p1, cv::Point2d p2, TranslatedGrasp& out,
                   std::string& message) {
  out.projected_p1_px = p1;
  out.projected_p2_px = p2;
  if (cv::norm(p1 - p2) < 1e-9) {
    message = "translated grasp points coincide, no grasp line";
    return false;
  }
  const auto pair = nearestHitPair(target, p1, p2);
  if (!pair) {
    std::ostringstream s;
    s << "the translated grasp line through (" << p1.x << ", " << p1.y << ") and (" << p2.x << ", " << p2.y
      << ") meets the target contours fewer than twice";
    message = s.str();
    return false;
  }
  out.points.p1 = pair->first.loc;
  out.points.p2 = pair->second.loc;
  out.points.p1_px = pair->first.point_px;
  out.points.p2_px = pair->second.point_px;
  out.snap1_px = cv::norm(out.points.p1_px - p1);
  out.snap2_px = cv::norm(out.points.p2_px - p2);
  return true;
}

}  // namespace gw
