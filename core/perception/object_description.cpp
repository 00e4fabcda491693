#include "perception/object_description.hpp"

#include <algorithm>
#include <stdexcept>

namespace gw {

const cv::Point2d& ObjectDescription::point(const LocationCoord& loc) const {
  return contours.at(static_cast<std::size_t>(loc.contour)).points.at(static_cast<std::size_t>(loc.point));
}

RrpCoord ObjectDescription::toRrp(const LocationCoord& loc) const {
  const Contour& c = contours.at(static_cast<std::size_t>(loc.contour));
  if (loc.point < 0 || static_cast<std::size_t>(loc.point) >= c.points.size())
    throw std::out_of_range("location point index out of range");
  if (c.reference.empty()) return {loc.contour, 0, loc.point};
  // Last reference index <= point (the list is increasing; points before the
  // first reference belong to the last span, wrapping around).
  auto it = std::upper_bound(c.reference.begin(), c.reference.end(), loc.point);
  if (it == c.reference.begin()) {
    const int r = static_cast<int>(c.reference.size()) - 1;
    const int n = static_cast<int>(c.points.size());
    return {loc.contour, r, loc.point + n - c.reference[static_cast<std::size_t>(r)]};
  }
  const int r = static_cast<int>(std::distance(c.reference.begin(), it)) - 1;
  return {loc.contour, r, loc.point - c.reference[static_cast<std::size_t>(r)]};
}

LocationCoord ObjectDescription::toLocation(const RrpCoord& rrp) const {
  const Contour& c = contours.at(static_cast<std::size_t>(rrp.contour));
  const int n = static_cast<int>(c.points.size());
  const int base = c.reference.empty() ? 0 : c.reference.at(static_cast<std::size_t>(rrp.ref));
  if (rrp.interp < 0 || rrp.interp >= n) throw std::out_of_range("RRP interp out of range");
  return {rrp.contour, (base + rrp.interp) % n};
}

}  // namespace gw
