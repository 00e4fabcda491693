// The control law on a pure-geometry loop (exact projection, no images):
// convergence, rate, rank reporting, safety.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "control/control_law.hpp"
#include "geometry_loop.hpp"

namespace gw {
namespace {

struct Start {
  double dx_m, dy_m, dz_m, yaw_deg;
};
std::ostream& operator<<(std::ostream& os, const Start& s) {
  return os << "(" << s.dx_m << ", " << s.dy_m << ", " << s.dz_m << " m, " << s.yaw_deg << " deg)";
}

const Start kStarts[] = {{0.03, 0.0, 0.0, 0},    {-0.04, 0.03, 0.02, 10},  {0.03, -0.04, -0.03, -30},
                         {0.02, 0.04, 0.05, 45}, {-0.03, -0.02, 0.03, 60}, {0.01, 0.01, -0.05, -60}};

struct LoopRun {
  bool converged = false;
  int frames = 0;
  ControlOutput last;
};

LoopRun runLoop(test::GeometryLoop& w, ControlParams p, int max_frames, std::mt19937* rng = nullptr) {
  ControlLaw law(p);
  const auto cams = controlCameras(w.calib);
  LoopRun r;
  for (int k = 0; k < max_frames; ++k) {
    r.last = law.compute(w.input(rng), cams);
    r.frames = k + 1;
    EXPECT_TRUE(r.last.velocity.allFinite());
    if (r.last.state == ControlState::Converged) {
      r.converged = true;
      break;
    }
    if (r.last.state == ControlState::Stopped) break;
    w.move(r.last.velocity);
  }
  return r;
}

class GeometryConvergence : public ::testing::TestWithParam<std::tuple<int, Start>> {};

TEST_P(GeometryConvergence, ReachesTheTargetBelowOnePixel) {
  const auto [dof, s] = GetParam();
  SCOPED_TRACE(::testing::Message() << dof << " dof from " << s);
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(s.dx_m, s.dy_m, s.dz_m, s.yaw_deg * M_PI / 180);
  ControlParams p;
  p.dof = dof;
  p.lambda_per_s = 2.0;
  p.max_linear_mps = 0.2;
  p.max_angular_radps = 2.0;
  p.convergence_threshold_px = 0.1;
  const LoopRun r = runLoop(w, p, 3000);
  ASSERT_TRUE(r.converged) << toString(r.last.state) << ": " << r.last.reason_text << " after " << r.frames
                           << " frames, error " << r.last.pixel_error_px << " px";
  EXPECT_LT(r.last.pixel_error_px, 1.0);
  // The grasp points reach their desired place in the gripper frame (1 mm).
  for (const auto& P : w.P_w) EXPECT_LT((w.wMe.inverse() * P - w.wMe_star.inverse() * P).norm(), 1e-3);
  if (dof == 4) {  // 4 d.o.f.: the pose is determined by the two stereo points
    EXPECT_LT(w.positionError_m(), 1e-3);
    EXPECT_LT(w.rotationError_deg(), 0.2);
  }
  if (dof == 6) {
    EXPECT_EQ(r.last.rank, 5);
    EXPECT_TRUE(r.last.rank_deficient);
    EXPECT_NE(r.last.rank_note.find("unobservable"), std::string::npos);
  } else {
    EXPECT_EQ(r.last.rank, 4);
    EXPECT_FALSE(r.last.rank_deficient);
  }
}
INSTANTIATE_TEST_SUITE_P(Starts, GeometryConvergence,
                         ::testing::Combine(::testing::Values(4, 6), ::testing::ValuesIn(kStarts)));

TEST(GeometryConvergence, AllInteractionMatrixChoicesConverge) {
  for (InteractionAt at : {InteractionAt::Desired, InteractionAt::Current, InteractionAt::Mean}) {
    SCOPED_TRACE(static_cast<int>(at));
    test::GeometryLoop w;
    w.wMe = poseXyzYaw(0.03, -0.02, 0.03, 40 * M_PI / 180);
    ControlParams p;
    p.interaction = at;
    p.lambda_per_s = 2.0;
    p.max_linear_mps = 0.2;
    p.max_angular_radps = 2.0;
    const LoopRun r = runLoop(w, p, 3000);
    EXPECT_TRUE(r.converged) << r.last.reason_text;
    EXPECT_LT(r.last.pixel_error_px, 1.0);
  }
}

TEST(GeometryConvergence, TheLiteralThesisSignDiverges) {
  // Sending the thesis's r_dot (eq. 6.34 with L of eq. 6.23) as the gripper velocity
  // amounts to flipping the sign of the velocity: the error grows.
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.01, 0.0, 0.0, 0);
  ControlParams p;
  p.lambda_per_s = 1.0;
  ControlLaw law(p);
  const auto cams = controlCameras(w.calib);
  const double e0 = law.compute(w.input(), cams).pixel_error_px;
  for (int k = 0; k < 30; ++k) w.move(-law.compute(w.input(), cams).velocity);
  EXPECT_GT(law.compute(w.input(), cams).pixel_error_px, 1.5 * e0);
}

// Discrete closed loop with period T and gain g = lambda T: without smoothing
// e(k+1) = (1 - g) e(k); with eq. 6.33, e(k+1) = e(k) - g (e(k) + e(k-1)) / 2, whose
// dominant root is r = ((1 - g/2) + sqrt((1 - g/2)^2 - 2 g)) / 2. Both ~ exp(-lambda T).
TEST(ErrorDecay, IsExponentialAtTheRateSetByLambda) {
  for (bool smoothing : {false, true})
    for (double lambda : {0.3, 1.0, 3.0}) {
      SCOPED_TRACE(::testing::Message() << "lambda " << lambda << " smoothing " << smoothing);
      test::GeometryLoop w;
      w.wMe = poseXyzYaw(0.004, -0.003, 0.003, 2 * M_PI / 180);  // small: the matrix ~ constant
      ControlParams p;
      p.lambda_per_s = lambda;
      p.smoothing = smoothing;
      p.max_linear_mps = p.max_angular_radps = 10;
      p.convergence_threshold_px = 0;  // never declared converged
      ControlLaw law(p);
      const auto cams = controlCameras(w.calib);
      std::vector<double> err;
      for (int k = 0; k < 200; ++k) {
        const ControlOutput o = law.compute(w.input(), cams);
        err.push_back(o.error_norm);
        w.move(o.velocity);
      }
      const double g = lambda * w.dt_s;
      const double r_analytic =
          smoothing ? ((1 - g / 2) + std::sqrt((1 - g / 2) * (1 - g / 2) - 2 * g)) / 2 : 1 - g;
      const int a = 50, b = 150;
      const double r_measured = std::pow(err[b] / err[a], 1.0 / (b - a));
      EXPECT_NEAR(std::log(r_measured), std::log(r_analytic), 0.05 * std::abs(std::log(r_analytic)));
      if (g <= 0.05)  // continuous-time rate exp(-lambda t) for a short period
        EXPECT_NEAR(-std::log(r_measured) / w.dt_s, lambda, 0.1 * lambda);
    }
}

TEST(Convergence, WithPixelNoiseStaysNearTheTarget) {
  std::mt19937 rng(7);
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.03, 0.02, 0.02, 30 * M_PI / 180);
  w.pixel_noise_px = 0.3;
  ControlParams p;
  p.lambda_per_s = 2.0;
  p.max_linear_mps = 0.2;
  p.max_angular_radps = 2.0;
  p.convergence_threshold_px = 1.5;
  const LoopRun r = runLoop(w, p, 3000, &rng);
  EXPECT_TRUE(r.converged) << r.last.reason_text;
  EXPECT_LT(w.positionError_m(), 3e-3);
}

// ---- Safety ---------------------------------------------------------------

ControlInput goodInput(test::GeometryLoop& w) {
  w.wMe = poseXyzYaw(0.02, 0.01, 0.0, 0.1);
  return w.input();
}

void expectStopped(const ControlOutput& o, StopReason r) {
  EXPECT_EQ(o.state, ControlState::Stopped);
  EXPECT_EQ(o.reason, r) << toString(o.reason) << ": " << o.reason_text;
  EXPECT_TRUE(o.velocity.isZero());
  EXPECT_FALSE(o.reason_text.empty());
}

TEST(Safety, ZeroVelocityAndAReason) {
  test::GeometryLoop w;
  const auto cams = controlCameras(w.calib);
  ControlLaw law;
  {
    ControlInput in = goodInput(w);
    in.grasp_valid = false;
    expectStopped(law.compute(in, cams), StopReason::NoGrasp);
    in.tracking_note = "tracking lost: no object in the right image";
    expectStopped(law.compute(in, cams), StopReason::TrackingLost);
  }
  {
    ControlInput in = goodInput(w);
    in.target_valid = false;
    expectStopped(law.compute(in, cams), StopReason::NoTarget);
  }
  {
    ControlInput in = goodInput(w);
    in.target_feasible = false;
    in.target_note = "grasp longer than the landmark";
    const ControlOutput o = law.compute(in, cams);
    expectStopped(o, StopReason::TargetInfeasible);
    EXPECT_NE(o.reason_text.find("landmark"), std::string::npos);
  }
  {
    ControlInput in = goodInput(w);
    in.current_px[1][0].x = NAN;
    expectStopped(law.compute(in, cams), StopReason::NotFinite);
    in = goodInput(w);
    in.target_Z_m[0][1] = std::numeric_limits<double>::infinity();
    expectStopped(law.compute(in, cams), StopReason::NotFinite);
  }
  {
    ControlInput in = goodInput(w);
    in.current_px[0][1] = {639.5, 100};
    expectStopped(law.compute(in, cams), StopReason::FeatureOutOfImage);
    in.current_px[0][1] = {-3, 100};
    expectStopped(law.compute(in, cams), StopReason::FeatureOutOfImage);
  }
  {
    ControlInput in = goodInput(w);
    in.current_Z_m[0][0] = -0.3;  // a wrong stereo match
    expectStopped(law.compute(in, cams), StopReason::DepthImplausible);
    in = goodInput(w);
    in.target_Z_m[1][1] = 0.001;
    expectStopped(law.compute(in, cams), StopReason::DepthImplausible);
  }
  {
    ControlInput in = goodInput(w);
    in.current_px[0][1] = in.current_px[0][0];
    in.current_px[1][1] = in.current_px[1][0];
    in.target_px[0][1] = in.target_px[0][0];
    in.target_px[1][1] = in.target_px[1][0];
    in.target_Z_m[0][1] = in.target_Z_m[0][0];
    in.target_Z_m[1][1] = in.target_Z_m[1][0];
    ControlParams p;
    p.dof = 4;
    ControlLaw l4(p);
    const ControlOutput o = l4.compute(in, cams);
    EXPECT_TRUE(o.velocity.allFinite());
    expectStopped(o, StopReason::Singular);
  }
}

TEST(Safety, SaturationKeepsTheDirection) {
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.04, -0.03, 0.05, 0.5);
  ControlParams p;
  p.lambda_per_s = 5;
  p.max_linear_mps = 0.01;
  p.max_angular_radps = 0.05;
  ControlLaw law(p);
  const ControlOutput o = law.compute(w.input(), controlCameras(w.calib));
  ASSERT_EQ(o.state, ControlState::Moving);
  EXPECT_TRUE(o.saturated);
  EXPECT_LE(o.velocity.head<3>().norm(), 0.01 + 1e-12);
  EXPECT_LE(o.velocity.tail<3>().norm(), 0.05 + 1e-12);
  EXPECT_NEAR(o.velocity.normalized().dot(o.velocity_unsaturated.normalized()), 1.0, 1e-12);
  EXPECT_EQ(o.velocity(3), 0.0);  // 4 dof: no wx, wy
  EXPECT_EQ(o.velocity(4), 0.0);
}

TEST(Convergence, NeedsKFramesBelowTheThreshold) {
  test::GeometryLoop w;  // at the target
  ControlParams p;
  p.convergence_frames = 3;
  ControlLaw law(p);
  const auto cams = controlCameras(w.calib);
  EXPECT_EQ(law.compute(w.input(), cams).state, ControlState::Moving);
  EXPECT_EQ(law.compute(w.input(), cams).state, ControlState::Moving);
  const ControlOutput o = law.compute(w.input(), cams);
  EXPECT_EQ(o.state, ControlState::Converged);
  EXPECT_TRUE(o.velocity.isZero());
  ControlInput in = w.input();
  in.new_grasp = true;  // a new grasp restarts the count
  EXPECT_EQ(law.compute(in, cams).state, ControlState::Moving);
}

TEST(Params, RoundTripThroughTheParameterSet) {
  ParameterSet ps(ControlParams::specs());
  ps.set("control_dof", std::string("6"));
  ps.set("interaction_matrix", std::string("mean"));
  ps.set("lambda_per_s", 0.7);
  const ControlParams p = ControlParams::fromParameters(ps);
  EXPECT_EQ(p.dof, 6);
  EXPECT_EQ(p.interaction, InteractionAt::Mean);
  EXPECT_DOUBLE_EQ(p.lambda_per_s, 0.7);
  for (const auto& s : ps.specs()) EXPECT_EQ(s.group, "control");
  EXPECT_THROW(ps.set("lambda_per_s", -1.0), ParameterError);
}

}  // namespace
}  // namespace gw
