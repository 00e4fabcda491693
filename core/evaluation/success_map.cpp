#include "evaluation/success_map.hpp"

#include <algorithm>
#include <cmath>

#include "execution/grasp_execution.hpp"

namespace gw {

float SuccessMap::at(int r, int c) const {
  if (stride <= 0 || probability.empty() || r < 0 || c < 0 || r >= map_samples || c >= map_samples)
    return NAN;
  const int gr = r / stride, gc = c / stride;
  if (gr >= probability.rows || gc >= probability.cols) return NAN;
  return probability(gr, gc);
}

SuccessMap computeSuccessMap(const QualityMap& map, const ObjectDescription& obj, const GraspParams& grasp,
                             const ExecutionParams& exec, const SuccessMapOptions& options,
                             const std::atomic<bool>* cancel, const std::function<void(int, int)>& progress) {
  SuccessMap out;
  const int n = static_cast<int>(map.samples.size());
  out.map_samples = n;
  out.stride = std::max(1, (n + std::max(1, options.max_rows) - 1) / std::max(1, options.max_rows));
  for (int r = 0; r < n; r += out.stride) out.rows.push_back(r);
  const int m = static_cast<int>(out.rows.size());
  out.probability = cv::Mat1f(m, m, NAN);
  ExecutionParams ep = exec;
  ep.mu = frictionFor(exec, grasp.beta_deg);
  ep.samples = exec.samples > 0 ? exec.samples : std::max(1, options.samples);
  ep.record_trace = false;
  out.samples = ep.samples;
  const ExecutionObject body = ExecutionObject::fromDescription(obj);
  const GripperProfile gripper = gripperOf(grasp);
  auto pointOf = [&](int sample) {
    const LocationCoord l = map.samples[static_cast<std::size_t>(sample)];
    return obj.contours[static_cast<std::size_t>(l.contour)].points[static_cast<std::size_t>(l.point)];
  };
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      if (cancel && *cancel) return out;
      Grasp g;
      g.p1_px = pointOf(out.rows[static_cast<std::size_t>(a)]);
      g.p2_px = pointOf(out.rows[static_cast<std::size_t>(b)]);
      const float p =
          static_cast<float>(robustSuccess(body, executionGraspOf(g, grasp), gripper, ep).probability);
      out.probability(a, b) = out.probability(b, a) = p;
    }
    if (progress) progress(a + 1, m);
  }
  out.complete = true;
  return out;
}

}  // namespace gw
