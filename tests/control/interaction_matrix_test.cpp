// The interaction matrices against independent finite-difference formulas.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/interaction_matrix.hpp"

namespace gw {
namespace {

/// Pose increment of a twist (v, w) applied for dt: rotation about w, then translation.
Eigen::Isometry3d twistStep(const Vector6& v, double dt) {
  Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
  d.translation() = v.head<3>() * dt;
  const double a = v.tail<3>().norm() * dt;
  if (a > 0) d.linear() = Eigen::AngleAxisd(a, v.tail<3>().normalized()).toRotationMatrix();
  return d;
}

Eigen::Vector2d normalizedOf(const Eigen::Vector3d& P) { return {P.x() / P.z(), P.y() / P.z()}; }

struct Case {
  Eigen::Vector3d P;
  Vector6 v;
};

class PointInteraction : public ::testing::TestWithParam<int> {};

// s_dot measured when the CAMERA moves with twist v (its own frame) = L v (standard sign).
TEST_P(PointInteraction, MatchesFiniteDifferencesOfTheProjection) {
  std::mt19937 rng(static_cast<unsigned>(GetParam()));
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d P(0.2 * u(rng), 0.2 * u(rng), 0.5 + 0.3 * (u(rng) + 1));
  Vector6 v;
  for (int k = 0; k < 6; ++k) v(k) = u(rng);
  SCOPED_TRACE(::testing::Message() << "P = " << P.transpose() << " v = " << v.transpose());
  const double dt = 1e-6;
  const Eigen::Isometry3d c0Mc1 = twistStep(v, dt);  // camera 1 seen from camera 0
  const Eigen::Vector3d P1 = c0Mc1.inverse() * P;
  const Eigen::Vector2d sdot = (normalizedOf(P1) - normalizedOf(P)) / dt;
  const Eigen::Vector2d x = normalizedOf(P);
  const Eigen::Vector2d predicted = pointInteraction(x.x(), x.y(), P.z()) * v;
  EXPECT_NEAR(predicted.x(), sdot.x(), 1e-4);
  EXPECT_NEAR(predicted.y(), sdot.y(), 1e-4);
  // The thesis matrix (eq. 6.30) has the opposite sign.
  EXPECT_TRUE(thesisPointInteraction(x.x(), x.y(), P.z()).isApprox(-pointInteraction(x.x(), x.y(), P.z())));
}
INSTANTIATE_TEST_SUITE_P(RandomPoints, PointInteraction, ::testing::Range(1, 9));

TEST(PointInteraction, ThesisFourDofColumnsAreEq623) {
  const double x = 0.1, y = -0.2, Z = 0.4;
  const Matrix26 L = thesisPointInteraction(x, y, Z);
  Eigen::Matrix<double, 2, 4> L4, expected;
  for (int k = 0; k < 4; ++k) L4.col(k) = L.col(kDof4Columns[k]);
  expected << 1 / Z, 0, -x / Z, -y, 0, 1 / Z, -y / Z, x;  // eq. 6.23 as printed
  EXPECT_TRUE(L4.isApprox(expected));
}

// cVe v_e is the camera twist produced by the gripper twist v_e (eq. 6.31).
TEST(TwistTransform, MatchesFiniteDifferencesOfTheCameraPose) {
  Eigen::Isometry3d cMe = Eigen::Isometry3d::Identity();
  cMe.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cMe.translation() = Eigen::Vector3d(0.06, -0.02, 0.1);
  Vector6 ve;
  ve << 0.1, -0.2, 0.05, 0.3, -0.1, 0.7;
  const double dt = 1e-6;
  // Camera displacement c0Mc1 = cMe * e0Me1 * eMc.
  const Eigen::Isometry3d c0Mc1 = cMe * twistStep(ve, dt) * cMe.inverse();
  Vector6 vc;
  vc.head<3>() = c0Mc1.translation() / dt;
  const Eigen::AngleAxisd aa(c0Mc1.linear());
  vc.tail<3>() = aa.axis() * aa.angle() / dt;
  EXPECT_TRUE((twistTransform(cMe) * ve).isApprox(vc, 1e-4)) << (twistTransform(cMe) * ve).transpose() << "\n"
                                                             << vc.transpose();
}

TEST(TwistTransform, FourDofBlockIsEq627) {
  const double a = 0.3, tx = 0.05, ty = -0.01;
  Eigen::Isometry3d cMe = Eigen::Isometry3d::Identity();
  cMe.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cMe.translation() = Eigen::Vector3d(tx, ty, 0.2);
  const Matrix66 V = twistTransform(cMe);
  Eigen::Matrix4d M4, expected;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M4(r, c) = V(kDof4Columns[r], kDof4Columns[c]);
  expected << std::cos(a), -std::sin(a), 0, ty, std::sin(a), std::cos(a), 0, -tx, 0, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(M4.isApprox(expected)) << M4;
}

TEST(StackedInteraction, SixDofHasRankFiveAndTheNullMotionIsTheRotationAboutTheGraspLine) {
  // Two 3D points seen by two cameras 12 cm apart.
  const Eigen::Vector3d P1_e(-0.03, 0.01, 0.3), P2_e(0.04, -0.02, 0.32);
  std::array<Eigen::Isometry3d, 2> cMe;
  std::array<std::array<PointFeature, 2>, 2> f{};
  for (int c = 0; c < 2; ++c) {
    cMe[c] = Eigen::Isometry3d::Identity();
    cMe[c].translation() = Eigen::Vector3d(c == 0 ? 0.06 : -0.06, 0, 0.05);
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d P = cMe[c] * (i == 0 ? P1_e : P2_e);
      f[c][i] = {P.x() / P.z(), P.y() / P.z(), P.z()};
    }
  }
  const Eigen::Matrix<double, 8, 6> L = stackedInteraction(f, f, cMe, InteractionAt::Desired);
  int rank = 0;
  Eigen::VectorXd null_dir;
  const Eigen::MatrixXd Lp = truncatedPseudoInverse(L, 1e-6, &rank, &null_dir);
  EXPECT_EQ(rank, 5);
  EXPECT_LT((L * null_dir).norm(), 1e-9);
  // The null motion is a rotation about the line P1 P2 (in e): w parallel to P2 - P1 and
  // the velocity of the points zero: v + w x P = 0 at P1.
  const Eigen::Vector3d w = null_dir.tail<3>(), v = null_dir.head<3>();
  EXPECT_NEAR(std::abs(w.normalized().dot((P2_e - P1_e).normalized())), 1.0, 1e-6);
  EXPECT_LT((v + w.cross(P1_e)).norm(), 1e-6);
  // Truncated pseudo-inverse: Lp L is the projector onto the 5-dim row space.
  const Eigen::MatrixXd Pr = Lp * L;
  EXPECT_TRUE((Pr * Pr).isApprox(Pr, 1e-9));
  EXPECT_NEAR(Pr.trace(), 5.0, 1e-9);
  // Four d.o.f.: full rank 4.
  Eigen::MatrixXd L4(8, 4);
  for (int k = 0; k < 4; ++k) L4.col(k) = L.col(kDof4Columns[k]);
  truncatedPseudoInverse(L4, 1e-6, &rank);
  EXPECT_EQ(rank, 4);
}

TEST(PseudoInverse, EqualsTheNormalEquationsFormWhenFullRank) {  // eq. 6.21, n > m
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(8, 4);
  const Eigen::MatrixXd expected = (A.transpose() * A).inverse() * A.transpose();
  EXPECT_TRUE(truncatedPseudoInverse(A, 1e-9).isApprox(expected, 1e-9));
}

}  // namespace
}  // namespace gw
