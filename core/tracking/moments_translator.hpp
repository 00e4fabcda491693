#pragma once
// Grasp translation through the relative description with respect to the
// second-order moments (thesis 5.3.2; description of 5.2.5).
// Invariant to translation, rotation and scale on the image
// plane (4 d.o.f.).
//
// The object frame is the centroid c and the unit direction e of the
// minimum-inertia axis, e_perp = (-e.v, e.u) (e rotated +90 deg, towards +v),
// lengths divided by sqrt(area). A grasp point p has the frame coordinates
//   x = (p - c).e / sqrt(A),   y = (p - c).e_perp / sqrt(A)          (px/px)
// which are equivalent to the thesis's (distC, angleWImin, distGP1, distGP2)
// (both fix the two points up to the same 4 d.o.f.) but stay defined when the
// grasp line is parallel to I_min. On the target, p' = c' + sqrt(A')(x e' + y e'_perp),
// then p'1, p'2 are snapped to the target contours (nearest intersections of
// the line p'1 p'2, as for the homography, thesis 5.3.3).
//
// 180 deg ambiguity: moments of order 2 give the axis, not its direction. The
// direction is chosen so that a third-order moment is positive on both
// descriptions: the skewness along the I_min axis, or along the perpendicular
// axis when the reference is more skewed that way (both change sign under a
// 180 deg turn). When that |skew| < skew_min on either description (a shape
// with a centre of symmetry, e.g. a rectangle) the sign is unreliable: the
// primary result still follows the skew sign and the flipped one is returned
// in `alternatives`; the tracker evaluates both and, among acceptable ones,
// keeps the one closest to the previous grasp (continuity along a sequence).
#include "tracking/translation.hpp"

namespace gw {

struct MomentsTranslatorParams {
  double skew_min = 0.05;        ///< |normalized third-order moment| below which the axis sign is ambiguous
  double anisotropy_min = 1e-3;  ///< (I_max - I_min)/(I_max + I_min) below which the axes are undefined
};

class MomentsTranslator final : public GraspTranslator {
 public:
  explicit MomentsTranslator(MomentsTranslatorParams p = {}) : params_(p) {}
  std::string name() const override { return "moments"; }
  TranslationResult translate(const GraspPoints& ref_grasp, const ObjectDescription& ref_obj,
                              const ObjectDescription& target_obj) const override;

 private:
  MomentsTranslatorParams params_;
};

/// Moments of `obj`: the stored ones when set (area > 0), else polygonMoments(obj.contours, 0.0).
ShapeMoments descriptionMoments(const ObjectDescription& obj);

}  // namespace gw
