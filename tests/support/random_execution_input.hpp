#pragma once
// Execution-simulator inputs decoded from bytes: shared by the libFuzzer target
// tests/fuzz/fuzz_execution.cpp and the seeded gtest tests/execution/random_input_test.cpp
// (which feeds it bytes from a std::mt19937_64). Random polygons (star-shaped or
// arbitrary, self-intersecting ones included), holes, degenerate contours
// (0-2 points, repeated or collinear points, huge or tiny coordinates).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "execution/execution.hpp"

namespace gw::test {

class ByteReader {
 public:
  ByteReader(const uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// A value in [lo, hi] from two bytes.
  double real(double lo, double hi) {
    const unsigned v = (static_cast<unsigned>(byte()) << 8) | byte();
    return lo + (hi - lo) * v / 65535.0;
  }
  bool empty() const { return pos_ >= size_; }

 private:
  const uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

struct RandomExecutionCase {
  ExecutionObject object;
  ExecutionGrasp grasp;
  GripperProfile gripper;
  ExecutionParams params;
};

inline std::vector<cv::Point2d> randomContour(ByteReader& in) {
  const int kind = in.byte() % 4, n = in.byte() % 40;
  const cv::Point2d c(in.real(0, 400), in.real(0, 400));
  const double scale = kind == 3 ? std::pow(10.0, in.real(-6, 6)) : in.real(0, 150);
  std::vector<cv::Point2d> pts;
  for (int i = 0; i < n; ++i) {
    if (kind == 0) {  // star-shaped
      const double a = 2 * CV_PI * i / std::max(1, n), r = scale * in.real(0.1, 1);
      pts.push_back(c + r * cv::Point2d(std::cos(a), std::sin(a)));
    } else if (kind == 1 && !pts.empty() && in.byte() % 3 == 0) {  // repeated point
      pts.push_back(pts.back());
    } else {
      pts.push_back(c + scale * cv::Point2d(in.real(-1, 1), in.real(-1, 1)));
    }
  }
  return pts;
}

inline RandomExecutionCase executionCaseFromBytes(const uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  RandomExecutionCase c;
  const int contours = in.byte() % 5;
  for (int k = 0; k < contours; ++k) c.object.contours.push_back(randomContour(in));
  c.grasp.center_px = {in.real(-50, 450), in.real(-50, 450)};
  c.grasp.angle_deg = in.real(-720, 720);
  c.grasp.opening_px = in.real(0, 600);
  c.gripper.jaw_width = in.real(0.01, 300);
  c.gripper.max_opening = in.real(0, 800);
  c.gripper.min_opening = std::min(c.gripper.max_opening, in.real(0, 100));
  c.params.mu = in.real(0, 3);
  c.params.step_px = in.real(0.05, 5);
  c.params.contact_tolerance_px = in.real(0.01, 3);
  c.params.max_steps = 1 + in.byte() * 4;
  c.params.record_trace = in.byte() % 2 == 0;
  return c;
}

inline bool finite(cv::Point2d p) { return std::isfinite(p.x) && std::isfinite(p.y); }

/// Every number of a result is finite.
inline bool executionResultFinite(const ExecutionResult& r) {
  auto poseOk = [](const ObjectPose& p) {
    return std::isfinite(p.rotation_deg) && finite(p.translation_px) && finite(p.pivot_px);
  };
  auto contactsOk = [](const std::vector<ExecutionContact>& ks) {
    for (const auto& k : ks)
      if (!finite(k.point_px) || !finite(k.normal)) return false;
    return true;
  };
  if (!poseOk(r.pose) || !contactsOk(r.contacts) || !std::isfinite(r.epsilon) ||
      !std::isfinite(r.final_opening_px) || !std::isfinite(r.mu))
    return false;
  for (const auto& t : r.first_touch)
    if (!finite(t.point_px) || !std::isfinite(t.half_opening_px)) return false;
  for (const auto& s : r.trace)
    if (!poseOk(s.pose) || !contactsOk(s.contacts) || !std::isfinite(s.half_opening1_px) ||
        !std::isfinite(s.half_opening2_px))
      return false;
  return true;
}

}  // namespace gw::test
