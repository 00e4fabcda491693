#pragma once
// The contour representation of the left selected object (thesis ch. 4: polygon by the GA,
// the optimal polygon, Douglas-Peucker, or a B-spline; pipeline/contour_representation.hpp),
// computed again only when the object's contours or the "contour" parameters changed: the
// GA takes seconds, a frame re-run with the same object must not.
#include <string>

#include "common/parameters.hpp"
#include "pipeline/contour_representation.hpp"
#include "pipeline/frame_result.hpp"

namespace gw {

class ContourCache {
 public:
  /// Sets r.contour (and r.timings.contour_ms when computed) for r.left_perception's
  /// selected object with the parameters `cp` (read from `params`' group "contour");
  /// r.contour.reused when the last result was reused.
  void represent(FrameResult& r, const ContourRepresentationParams& cp, const ParameterSet& params,
                 const ContourGaProgress& progress);

 private:
  std::string key_;  ///< parameters and contours of last_
  ContourRepresentationResult last_;
};

}  // namespace gw
