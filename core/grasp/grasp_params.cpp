#include <cmath>

#include "common/error.hpp"
#include "common/param_table.hpp"
#include "grasp/grasp.hpp"

namespace gw {

namespace {
void checkOpening(const GraspParams& r) {
  if (r.min_opening_px > r.max_opening_px)
    throw ParameterError("min_opening_px = " + std::to_string(r.min_opening_px) +
                         " exceeds max_opening_px = " + std::to_string(r.max_opening_px));
}
}  // namespace

const ParamTable<GraspParams>& GraspParams::table() {
  using F = ParamFields<GraspParams>;
  using P = GraspParams;
  static const ParamTable<GraspParams> t(
      "grasp",
      {
          F::real("alpha_deg", &P::alpha_deg, 0, 179.9, "deg",
                  "curvature threshold: curvature angle at each grasp point must be >= this (180 = flat)"),
          F::real("beta_deg", &P::beta_deg, 0.1, 90, "deg",
                  "angular threshold: |angle between contour normal and grasp line| must be <= this"),
          F::real("gamma_px", &P::gamma_px, 0.1, 100000, "px",
                  "distance threshold: grasp line to centroid distance must be <= this"),
          F::real("finger_width_px", &P::finger_width_px, 1, 1000, "px",
                  "projected finger width; curvature neighbourhood 2k spans it"),
          F::choice("curvature_function", &P::curvature_function, kCurvatureFunctionTable,
                    "discrete curvature function of the contour"),
          F::choice("region_accumulation", &P::region_accumulation, kRegionAccumulationTable,
                    "grasp region limit: accumulated turning of the region (bending) or sum of "
                    "alpha_i-alpha (excess, literal thesis)"),
          F::real("region_bending_limit_deg", &P::region_bending_limit_deg, 1, 100000, "deg",
                  "bending mode: close a grasp region when it has turned by this angle"),
          F::real("region_excess_limit_deg", &P::region_excess_limit_deg, 1, 1000000, "deg",
                  "excess mode: close a grasp region when sum(alpha_i - alpha) reaches this"),
          F::real("min_region_length_px", &P::min_region_length_px, 0, 10000, "px",
                  "grasp regions shorter than this along the contour are dropped"),
          F::boolean("use_holes", &P::use_holes, "search grasp regions on internal contours (holes) too"),
          F::boolean("exhaustive_refinement", &P::exhaustive_refinement,
                     "score every point pair of each compatible region pair (no bound; the same "
                     "selection, slower: the branch and bound's oracle)"),
          F::real("min_opening_px", &P::min_opening_px, 0, 100000, "px",
                  "gripper minimum distance between the fingers"),
          F::real("max_opening_px", &P::max_opening_px, 0, 100000, "px",
                  "gripper maximum distance between the fingers"),
          F::real("clearance_px", &P::clearance_px, 0, 10000, "px",
                  "pre-grasp clearance each side: rectangle opening = contact distance + 2 clearance"),
          F::boolean(
              "jaw_fit_check", &P::jaw_fit_check,
              "fail a candidate whose jaw (finger_width_px) is wider than the flat contour it lands on "
              "(jaw_fit1/2; off: reported only)"),
          F::choice("quality_preset", &P::quality_preset, kQualityPresetTable,
                    "global quality weights: default (gripper terms, all weights 1), thesis (alpha, beta, "
                    "gamma 1, thesis 5.2.7), mechanics (default, then its best mechanics_candidates "
                    "reordered by simulated robust success), custom (the quality_weight_* parameters)"),
          F::real("quality_weight_alpha", &P::quality_weight_alpha, 0, 1000, "",
                  "weight of the normalized curvature measure in the global quality"),
          F::real("quality_weight_beta", &P::quality_weight_beta, 0, 1000, "",
                  "weight of the normalized angular measure in the global quality"),
          F::real("quality_weight_gamma", &P::quality_weight_gamma, 0, 1000, "",
                  "weight of the normalized centroid-distance measure in the global quality"),
          F::real("quality_weight_opening", &P::quality_weight_opening, 0, 1000, "",
                  "custom: weight of opening / sqrt(area) (closer points grasp better)"),
          F::real("quality_weight_torque", &P::quality_weight_torque, 0, 1000, "",
                  "custom: weight of |grasp centre - centroid| / radius of gyration (torque arm)"),
          F::real("quality_weight_jaw", &P::quality_weight_jaw, 0, 1000, "",
                  "custom: weight of the jaws' overhang off their flat regions (finger width vs region)"),
          F::real("quality_weight_range", &P::quality_weight_range, 0, 1000, "",
                  "custom: weight of the pre-grasp opening / max_opening_px (gripper range used)"),
          F::real("quality_weight_ends", &P::quality_weight_ends, 0, 1000, "",
                  "custom: weight of the nearness of the grasp centre to the object's ends (major axis)"),
          F::real("quality_weight_gap", &P::quality_weight_gap, 0, 1000, "",
                  "custom: weight of the share of the jaws' closing segment over a gap (squeeze) or over "
                  "material (expansion)"),
      },
      checkOpening);
  return t;
}

std::vector<ParamSpec> GraspParams::specs() { return table().specs(); }
GraspParams GraspParams::fromParameters(const ParameterSet& p) {
  GraspParams r = table().fromParameters(p);
  r.setWeights(presetWeights(r.quality_preset, r.weights()));
  return r;
}

void GraspParams::setWeights(const QualityWeights& w) {
  quality_weight_alpha = w.alpha;
  quality_weight_beta = w.beta;
  quality_weight_gamma = w.gamma;
  quality_weight_opening = w.opening;
  quality_weight_torque = w.torque;
  quality_weight_jaw = w.jaw;
  quality_weight_range = w.range;
  quality_weight_ends = w.ends;
  quality_weight_gap = w.gap;
}
void GraspParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

}  // namespace gw
