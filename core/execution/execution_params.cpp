#include <cmath>

#include "common/error.hpp"
#include "common/geometry.hpp"
#include "common/param_table.hpp"
#include "execution/execution.hpp"

namespace gw {

namespace {
const ParamTable<ExecutionParams>& table() {
  using F = ParamFields<ExecutionParams>;
  using P = ExecutionParams;
  static const ParamTable<ExecutionParams> t(
      "execution",
      {
          F::real("friction_mu", &P::mu, -1, 100, "",
                  "pad friction coefficient (Coulomb); < 0: tan(beta_deg), beta's friction cone"),
          F::real("execution_step_px", &P::step_px, 0.01, 100, "px",
                  "jaw / object displacement per simulation step"),
          F::real("contact_tolerance_px", &P::contact_tolerance_px, 0.001, 100, "px",
                  "a point this close to a pad touches it"),
          F::integer("execution_max_steps", &P::max_steps, 1, 1000000, "",
                     "squeeze steps before the simulation gives up (slips)"),
          F::boolean("execution_trace", &P::record_trace, "keep every simulation step (for animation)"),
          F::integer("robust_samples", &P::samples, 0, 1000000, "",
                     "robust success: Monte-Carlo samples (0: not computed)"),
          F::integer("robust_seed", &P::seed, 0, std::int64_t{1} << 62, "",
                     "robust success: std::mt19937_64 seed"),
          F::real("robust_sigma_center_px", &P::sigma_center_px, 0, 10000, "px",
                  "robust success: sigma of the grasp centre, each axis"),
          F::real("robust_sigma_angle_deg", &P::sigma_angle_deg, 0, 180, "deg",
                  "robust success: sigma of the closing direction"),
          F::real("robust_sigma_mu", &P::sigma_mu, 0, 100, "",
                  "robust success: sigma of mu (clamped to >= 0)"),
          F::real("robust_sigma_pose_deg", &P::sigma_pose_deg, 0, 180, "deg",
                  "robust success: sigma of the object's rotation about its centroid"),
          F::real("robust_sigma_pose_px", &P::sigma_pose_px, 0, 10000, "px",
                  "robust success: sigma of the object's translation, each axis"),
      });
  return t;
}
}  // namespace

std::vector<ParamSpec> ExecutionParams::specs() { return table().specs(); }
ExecutionParams ExecutionParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void ExecutionParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

double frictionFor(const ExecutionParams& params, double beta_deg) {
  if (params.mu >= 0) return params.mu;
  return std::tan(std::clamp(beta_deg, 0.0, 89.9) * kDegToRad);
}

cv::Point2d ObjectPose::apply(cv::Point2d p) const {
  const double a = rotation_deg * kDegToRad, c = std::cos(a), s = std::sin(a);
  const cv::Point2d q = p - pivot_px;
  return pivot_px + cv::Point2d(c * q.x - s * q.y, s * q.x + c * q.y) + translation_px;
}

ExecutionObject ExecutionObject::fromDescription(const ObjectDescription& obj) {
  ExecutionObject o;
  for (const auto& c : obj.contours) o.contours.push_back(c.points);
  return o;
}

}  // namespace gw
