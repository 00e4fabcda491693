#pragma once
// The contacts of the two jaws and the antipodal test (Nguyen 1988): a grasp
// with two parallel pads holds when some point of jaw 1's contact and some
// point of jaw 2's have their joining line inside both friction cones (half
// angle atan mu about each contact's inward normal). Local frame of the grasp
// (jaw_strip.hpp): jaw 1 is at t = t1 (pad outward normal of the object there:
// -d), jaw 2 at t = t2 > t1 (+d).
#include <vector>

#include "execution/execution.hpp"
#include "execution/jaw_strip.hpp"

namespace gw {

/// One jaw's contact: the object's extreme vertex and its edges parallel to the
/// pad within 0.5 deg (their points within tolerance of the pad) form a segment
/// s in [s_lo, s_hi] with the pad's normal (a rigid pad can push anywhere on
/// their convex hull); the pad's ends touching an edge are points with the
/// edge's normal.
struct JawContact {
  int jaw = 0;
  double t = 0;
  bool has_face = false;
  double s_lo = 0, s_hi = 0;
  std::vector<StripPoint> ends;
};

/// Builds jaw `jaw`'s contact at t from the strip points within tolerance of it.
JawContact jawContact(const std::vector<StripPoint>& pts, int jaw, double t);
/// The antipodal test above.
bool antipodal(const JawContact& j1, const JawContact& j2, double mu);
/// The contacts as points with outward normals, world frame (a face: its two ends).
std::vector<ExecutionContact> worldContacts(const JawContact& j1, const JawContact& j2, const JawFrame& f);

}  // namespace gw
