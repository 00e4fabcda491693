#include <cmath>

#include "common/error.hpp"
#include "grasp/grasp.hpp"

namespace gw {

std::vector<ParamSpec> GraspParams::specs() {
  const std::string g = "grasp";
  return {
      ParamSpec::real("alpha_deg", 160, 0, 179.9, "deg",
                      "curvature threshold: curvature angle at each grasp point must be >= this (180 = flat)",
                      g),
      ParamSpec::real("beta_deg", 10, 0.1, 90, "deg",
                      "angular threshold: |angle between contour normal and grasp line| must be <= this", g),
      ParamSpec::real("gamma_px", 25, 0.1, 100000, "px",
                      "distance threshold: grasp line to centroid distance must be <= this", g),
      ParamSpec::real("finger_width_px", 9, 1, 1000, "px",
                      "projected finger width; curvature neighbourhood 2k spans it", g),
      ParamSpec::choice("curvature_function", "k_torsion", {"k_torsion", "k_cosine", "k_curvature"},
                        "discrete curvature function of the contour", g),
      ParamSpec::choice("region_accumulation", "bending", {"bending", "excess"},
                        "grasp region limit: accumulated turning of the region (bending) or sum of "
                        "alpha_i-alpha (excess, literal thesis)",
                        g),
      ParamSpec::real("region_bending_limit_deg", 40, 1, 100000, "deg",
                      "bending mode: close a grasp region when it has turned by this angle", g),
      ParamSpec::real("region_excess_limit_deg", 600, 1, 1000000, "deg",
                      "excess mode: close a grasp region when sum(alpha_i - alpha) reaches this", g),
      ParamSpec::real("min_region_length_px", 5, 0, 10000, "px",
                      "grasp regions shorter than this along the contour are dropped", g),
      ParamSpec::boolean("use_holes", true, "search grasp regions on internal contours (holes) too", g),
      ParamSpec::real("refine_radius_px", 6, 0, 10000, "px",
                      "refinement neighbourhood around the region centres, along the contour", g),
      ParamSpec::boolean(
          "refine_centroid_seed", true,
          "also refine around where the ideal grasp line through the centroid meets the regions", g),
      ParamSpec::boolean("exhaustive_refinement", false,
                         "refine over every point pair of each compatible region pair", g),
      ParamSpec::real("min_opening_px", 0, 0, 100000, "px", "gripper minimum distance between the fingers",
                      g),
      ParamSpec::real("max_opening_px", 10000, 0, 100000, "px",
                      "gripper maximum distance between the fingers", g),
      ParamSpec::real("quality_weight_alpha", 1, 0, 1000, "",
                      "weight of the normalized curvature measure in the global quality", g),
      ParamSpec::real("quality_weight_beta", 1, 0, 1000, "",
                      "weight of the normalized angular measure in the global quality", g),
      ParamSpec::real("quality_weight_gamma", 1, 0, 1000, "",
                      "weight of the normalized centroid-distance measure in the global quality", g),
      ParamSpec::real("quality_weight_opening", 0.25, 0, 1000, "",
                      "weight of opening / sqrt(area) in the global quality (closer points grasp better)", g),
  };
}

GraspParams GraspParams::fromParameters(const ParameterSet& p) {
  GraspParams r;
  auto num = [&](const char* n, double& v) {
    if (p.has(n)) v = p.getDouble(n);
  };
  auto flag = [&](const char* n, bool& v) {
    if (p.has(n)) v = p.getBool(n);
  };
  num("alpha_deg", r.alpha_deg);
  num("beta_deg", r.beta_deg);
  num("gamma_px", r.gamma_px);
  num("finger_width_px", r.finger_width_px);
  if (p.has("curvature_function"))
    r.curvature_function = curvatureFunctionFromName(p.getString("curvature_function"));
  if (p.has("region_accumulation")) {
    const std::string& s = p.getString("region_accumulation");
    if (s == "bending")
      r.region_accumulation = RegionAccumulation::Bending;
    else if (s == "excess")
      r.region_accumulation = RegionAccumulation::Excess;
    else
      throw ParameterError("region_accumulation = '" + s + "' is not one of {bending, excess}");
  }
  num("region_bending_limit_deg", r.region_bending_limit_deg);
  num("region_excess_limit_deg", r.region_excess_limit_deg);
  num("min_region_length_px", r.min_region_length_px);
  flag("use_holes", r.use_holes);
  num("refine_radius_px", r.refine_radius_px);
  flag("refine_centroid_seed", r.refine_centroid_seed);
  flag("exhaustive_refinement", r.exhaustive_refinement);
  num("min_opening_px", r.min_opening_px);
  num("max_opening_px", r.max_opening_px);
  num("quality_weight_alpha", r.quality_weight_alpha);
  num("quality_weight_beta", r.quality_weight_beta);
  num("quality_weight_gamma", r.quality_weight_gamma);
  num("quality_weight_opening", r.quality_weight_opening);
  if (r.min_opening_px > r.max_opening_px)
    throw ParameterError("min_opening_px = " + std::to_string(r.min_opening_px) +
                         " exceeds max_opening_px = " + std::to_string(r.max_opening_px));
  return r;
}

}  // namespace gw
