// The pre-inverted control step (the pseudo-inverse at the desired features kept while the
// target is): the same velocity as a law that inverts every step, one inversion per target
// or camera change, and the fixed-size pseudo-inverse equal to the dynamic one.
#include <gtest/gtest.h>

#include "control/control_law.hpp"
#include "control/interaction_inverse.hpp"
#include "geometry_loop.hpp"

namespace gw {
namespace {

/// The loop driven by `law`; at each step a fresh law (which inverts on its first step) gives
/// the reference velocity. The target moves at step 40, the right camera's mount at step 80.
void expectEqualToFreshInversions(ControlParams p, long expected_inversions) {
  p.smoothing = false;  // a fresh law has no s(t-1)
  p.stall_frames = 0;
  p.convergence_frames = 1000;
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.02, -0.01, 0.02, 0.2);
  ControlLaw law(p);
  for (int k = 0; k < 120; ++k) {
    if (k == 40) w.wMe_star = poseXyzYaw(0.01, 0.005, -0.01, -0.1);
    if (k == 80) w.calib.right_mount.tx_m += 0.01;  // the right camera moved on the gripper
    const auto cams = controlCameras(w.calib);
    const ControlInput in = w.input();
    const ControlOutput o = law.compute(in, cams);
    const ControlOutput ref = ControlLaw(p).compute(in, cams);
    ASSERT_EQ(o.state, ControlState::Moving) << "step " << k << ": " << o.reason_text;
    EXPECT_EQ(o.velocity, ref.velocity) << "step " << k;
    EXPECT_EQ(o.velocity_unsaturated, ref.velocity_unsaturated) << "step " << k;
    EXPECT_EQ(o.rank, ref.rank);
    EXPECT_EQ(o.unobservable_motion, ref.unobservable_motion);
    EXPECT_EQ(o.rank_note, ref.rank_note);
    w.move(o.velocity);
  }
  EXPECT_EQ(law.inversions(), expected_inversions);
}

TEST(PreInvertedStep, EqualsAFreshInversion4Dof) { expectEqualToFreshInversions(ControlParams{}, 3); }

TEST(PreInvertedStep, EqualsAFreshInversion6Dof) {
  ControlParams p;
  p.dof = 6;
  expectEqualToFreshInversions(p, 3);
}

TEST(PreInvertedStep, TheCurrentFeaturesAreInvertedEveryStep) {
  ControlParams p;
  p.interaction = InteractionAt::Current;
  expectEqualToFreshInversions(p, 120);
}

TEST(PreInvertedStep, ADofChangeInvertsAgain) {
  test::GeometryLoop w;
  w.wMe = poseXyzYaw(0.02, -0.01, 0.02, 0.2);
  const auto cams = controlCameras(w.calib);
  ControlLaw law;
  law.compute(w.input(), cams);
  law.compute(w.input(), cams);
  EXPECT_EQ(law.inversions(), 1);
  ControlParams p;
  p.dof = 6;
  law.setParams(p);
  const ControlOutput o = law.compute(w.input(), cams);
  EXPECT_EQ(law.inversions(), 2);
  EXPECT_EQ(o.rank, 5);
}

class FixedPseudoInverse : public ::testing::TestWithParam<unsigned> {};

TEST_P(FixedPseudoInverse, EqualsTheDynamicOne) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix<double, 8, 6> A;
  for (int i = 0; i < A.size(); ++i) A.data()[i] = u(rng);
  if (GetParam() % 2) A.col(5) = 0.3 * A.col(1) - A.col(2);  // rank 5
  int rank_d = 0, rank_f = 0;
  Eigen::VectorXd null_d;
  Vector6 null_f;
  const Eigen::MatrixXd Pd = truncatedPseudoInverse(A, 1e-6, &rank_d, &null_d);
  const Eigen::Matrix<double, 6, 8> Pf = truncatedPseudoInverseFixed<6>(A, 1e-6, rank_f, null_f);
  EXPECT_EQ(rank_f, rank_d);
  EXPECT_EQ(rank_f, GetParam() % 2 ? 5 : 6);
  EXPECT_LT((Pf - Pd).norm(), 1e-12 * Pd.norm());
  EXPECT_LT(std::min((null_f - null_d).norm(), (null_f + null_d).norm()), 1e-9);
  const Eigen::Matrix<double, 8, 4> A4 = A.leftCols<4>();
  Eigen::Matrix<double, 4, 1> null4;
  const Eigen::Matrix<double, 4, 8> P4 = truncatedPseudoInverseFixed<4>(A4, 1e-6, rank_f, null4);
  EXPECT_EQ(rank_f, 4);
  EXPECT_LT((P4 * A4 - Eigen::Matrix4d::Identity()).norm(), 1e-12);
}
INSTANTIATE_TEST_SUITE_P(Seeds, FixedPseudoInverse, ::testing::Range(1u, 21u));

}  // namespace
}  // namespace gw
