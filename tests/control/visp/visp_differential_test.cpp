// Differential test of the visual-servoing maths against ViSP (libvisp-dev):
// vpFeaturePoint::interaction(), vpVelocityTwistMatrix and vpServo against
// pointInteraction(), twistTransform(), stackedInteraction() and
// ControlLaw::compute(), over 1000 seeded random stereo configurations each, to 1e-9.
// Linked against ViSP in this executable only (tests/CMakeLists.txt); skipped where
// ViSP is not installed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/control_law.hpp"
#include "control/interaction_matrix.hpp"

#ifdef GW_HAVE_VISP
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/visual_features/vpGenericFeature.h>
#include <visp3/vs/vpServo.h>
#endif

namespace gw {
namespace {

#ifdef GW_HAVE_VISP
constexpr int kConfigurations = 1000;
constexpr double kTol = 1e-9;

/// A consistent stereo configuration: two grasp points fixed to the object, seen by
/// two cameras fixed to the gripper, at the target pose (desired) and at a pose
/// displaced by a few cm / degrees (current).
struct Config {
  std::array<ControlCamera, 2> cams;
  std::array<std::array<PointFeature, 2>, 2> cur{}, des{};
  double lambda_per_s = 0.5;
};

Eigen::Isometry3d randomPose(std::mt19937& rng, double t_m, double angle_deg) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(u(rng) * angle_deg * M_PI / 180, axis).toRotationMatrix();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * t_m;
  return T;
}

/// Projects P_e into camera c; false when behind the camera or outside the image (20 px margin).
bool project(const ControlCamera& K, const Eigen::Vector3d& P_e, PointFeature& f) {
  const Eigen::Vector3d P = K.cMe * P_e;
  if (P.z() < 0.1) return false;
  f = {P.x() / P.z(), P.y() / P.z(), P.z()};
  const double u = K.u0_px + K.fx_px * f.x, v = K.v0_px + K.fy_px * f.y;
  return u > 20 && v > 20 && u < K.width_px - 21 && v < K.height_px - 21;
}

Config randomConfig(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  for (;;) {
    Config c;
    c.lambda_per_s = 0.1 + 2 * u(rng);
    // Left camera somewhere behind the gripper, right camera 6-14 cm beside it.
    const Eigen::Isometry3d cMe_l = randomPose(rng, 0.1, 20);
    Eigen::Isometry3d lMr = randomPose(rng, 0.02, 8);  // right camera pose in the left frame
    lMr.translation().x() += 0.06 + 0.08 * u(rng);
    for (int k = 0; k < 2; ++k) {
      ControlCamera& K = c.cams[static_cast<std::size_t>(k)];
      K.fx_px = 400 + 600 * u(rng);
      K.fy_px = K.fx_px * (0.95 + 0.1 * u(rng));
      K.u0_px = 300 + 40 * u(rng);
      K.v0_px = 220 + 40 * u(rng);
      K.cMe = k == 0 ? cMe_l : lMr.inverse() * cMe_l;
    }
    // Grasp points 4-15 cm apart, 0.3-1.5 m in front of the left camera, in e.
    const Eigen::Vector3d mid_c(0.2 * (u(rng) - 0.5), 0.15 * (u(rng) - 0.5), 0.3 + 1.2 * u(rng));
    const Eigen::Vector3d half =
        randomPose(rng, 0, 180).linear() * Eigen::Vector3d(0.02 + 0.055 * u(rng), 0, 0);
    const std::array<Eigen::Vector3d, 2> P_e{cMe_l.inverse() * (mid_c - half),
                                             cMe_l.inverse() * (mid_c + half)};
    const Eigen::Isometry3d move = randomPose(rng, 0.02, 8);  // object displacement in e
    bool ok = true;
    for (std::size_t k = 0; k < 2; ++k)
      for (std::size_t i = 0; i < 2; ++i)
        ok = ok && project(c.cams[k], P_e[i], c.des[k][i]) && project(c.cams[k], move * P_e[i], c.cur[k][i]);
    if (ok) return c;
  }
}

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& T) {
  vpHomogeneousMatrix M;
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned k = 0; k < 4; ++k) M[r][k] = T.matrix()(r, k);
  return M;
}

/// max |a - b| over the entries of an Eigen matrix and a ViSP matrix of the same size.
template <class M>
double maxDiff(const M& a, const vpArray2D<double>& b) {
  EXPECT_EQ(static_cast<unsigned>(a.rows()), b.getRows());
  EXPECT_EQ(static_cast<unsigned>(a.cols()), b.getCols());
  double d = 0;
  for (unsigned r = 0; r < b.getRows(); ++r)
    for (unsigned k = 0; k < b.getCols(); ++k) d = std::max(d, std::abs(a(r, k) - b[r][k]));
  return d;
}

vpMatrix vispPointInteraction(const PointFeature& f) {
  vpFeaturePoint p;
  p.buildFrom(f.x, f.y, f.Z_m);
  return p.interaction();
}

/// ViSP's stacked matrix: per camera and point, vpFeaturePoint L times cVe.
vpMatrix vispStacked(const Config& c, InteractionAt at) {
  vpMatrix L(8, 6);
  for (std::size_t k = 0; k < 2; ++k) {
    const vpVelocityTwistMatrix cVe(toVisp(c.cams[k].cMe));
    for (std::size_t i = 0; i < 2; ++i) {
      const vpMatrix Ld = vispPointInteraction(c.des[k][i]), Lc = vispPointInteraction(c.cur[k][i]);
      const vpMatrix Lp = at == InteractionAt::Desired   ? Ld
                          : at == InteractionAt::Current ? Lc
                                                         : 0.5 * (Lc + Ld);
      L.insert(Lp * cVe, static_cast<unsigned>(4 * k + 2 * i), 0);
    }
  }
  return L;
}

/// The project's law through ControlLaw::compute (first frame, no smoothing memory, no saturation).
ControlOutput projectLaw(const Config& c, int dof, InteractionAt at) {
  ControlParams p;
  p.lambda_per_s = c.lambda_per_s;
  p.dof = dof;
  p.interaction = at;
  p.max_linear_mps = p.max_angular_radps = 1e9;
  p.convergence_threshold_px = 0;
  ControlInput in;
  in.grasp_valid = in.target_valid = in.target_feasible = in.new_grasp = true;
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < 2; ++i) {
      const ControlCamera& K = c.cams[k];
      const PointFeature &s = c.cur[k][i], &d = c.des[k][i];
      in.current_px[k][i] = {K.u0_px + K.fx_px * s.x, K.v0_px + K.fy_px * s.y};
      in.target_px[k][i] = {K.u0_px + K.fx_px * d.x, K.v0_px + K.fy_px * d.y};
      in.current_Z_m[k][i] = s.Z_m;
      in.target_Z_m[k][i] = d.Z_m;
    }
  return ControlLaw(p).compute(in, c.cams);
}

/// vpServo on the 8 stereo features. vpServo holds one cVe, so each 2-vector is a
/// vpGenericFeature carrying its vpFeaturePoint matrix already multiplied by its
/// camera's cVe (the matrix with respect to v_e); cVe = I and eJe selects the d.o.f.
vpColVector vispLaw(const Config& c, int dof, InteractionAt at) {
  std::vector<vpGenericFeature> s(4, vpGenericFeature(2)), sd(4, vpGenericFeature(2));
  vpServo task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(at == InteractionAt::Desired   ? vpServo::DESIRED
                                : at == InteractionAt::Current ? vpServo::CURRENT
                                                               : vpServo::MEAN,
                                vpServo::PSEUDO_INVERSE);
  task.setLambda(c.lambda_per_s);
  task.setPseudoInverseThreshold(ControlParams{}.rank_tolerance);
  task.set_cVe(vpVelocityTwistMatrix());
  vpMatrix eJe(6, static_cast<unsigned>(dof), 0.0);
  for (unsigned j = 0; j < static_cast<unsigned>(dof); ++j)
    eJe[dof == 6 ? j : static_cast<unsigned>(kDof4Columns[j])][j] = 1;
  task.set_eJe(eJe);
  for (std::size_t k = 0; k < 2; ++k) {
    const vpVelocityTwistMatrix cVe(toVisp(c.cams[k].cMe));
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t n = 2 * k + i;
      s[n].set_s(c.cur[k][i].x, c.cur[k][i].y);
      s[n].setInteractionMatrix(vispPointInteraction(c.cur[k][i]) * cVe);
      sd[n].set_s(c.des[k][i].x, c.des[k][i].y);
      sd[n].setInteractionMatrix(vispPointInteraction(c.des[k][i]) * cVe);
      task.addFeature(s[n], sd[n]);
    }
  }
  const vpColVector q = task.computeControlLaw();
  vpColVector v(6, 0.0);
  for (unsigned j = 0; j < q.getRows(); ++j) v[dof == 6 ? j : static_cast<unsigned>(kDof4Columns[j])] = q[j];
  return v;
}

TEST(ViSP, PointInteractionAndTwistTransformAgree) {
  std::mt19937 rng(20261214);
  double worst_L = 0, worst_V = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    const Config c = randomConfig(rng);
    for (std::size_t k = 0; k < 2; ++k) {
      worst_V = std::max(
          worst_V, maxDiff(twistTransform(c.cams[k].cMe), vpVelocityTwistMatrix(toVisp(c.cams[k].cMe))));
      for (std::size_t i = 0; i < 2; ++i) {
        const PointFeature& f = c.cur[k][i];
        worst_L = std::max(worst_L, maxDiff(pointInteraction(f.x, f.y, f.Z_m), vispPointInteraction(f)));
        // The literal thesis matrix (eq. 6.30) is ViSP's with the opposite sign.
        worst_L =
            std::max(worst_L, maxDiff(-thesisPointInteraction(f.x, f.y, f.Z_m), vispPointInteraction(f)));
      }
    }
  }
  std::cout << "max |L - L_visp| = " << worst_L << ", max |cVe - cVe_visp| = " << worst_V << "\n";
  EXPECT_LT(worst_L, kTol);
  EXPECT_LT(worst_V, kTol);
}

TEST(ViSP, StackedMatrixAgrees) {
  std::mt19937 rng(7);
  double worst = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    const Config c = randomConfig(rng);
    for (InteractionAt at : {InteractionAt::Desired, InteractionAt::Current, InteractionAt::Mean}) {
      const auto L = stackedInteraction(c.cur, c.des, {c.cams[0].cMe, c.cams[1].cMe}, at);
      worst = std::max(worst, maxDiff(L, vispStacked(c, at)));
    }
  }
  std::cout << "max |L_stacked - L_stacked_visp| = " << worst << "\n";
  EXPECT_LT(worst, kTol);
}

/// One camera at a time, with real vpFeaturePoint features in vpServo and cVe, eJe
/// set on the task, against the project's building blocks: the camera's rows of
/// stackedInteraction(), truncatedPseudoInverse() and v_e = -lambda L^+ (s - s*).
TEST(ViSP, MonoCameraLawAgreesWithVpServoOnFeaturePoints) {
  std::mt19937 rng(1234);
  double worst = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    const Config c = randomConfig(rng);
    const auto L8 = stackedInteraction(c.cur, c.des, {c.cams[0].cMe, c.cams[1].cMe}, InteractionAt::Desired);
    for (std::size_t k = 0; k < 2; ++k)
      for (int dof : {4, 6}) {
        Eigen::MatrixXd L(4, dof);
        for (int j = 0; j < dof; ++j)
          L.col(j) = L8.block<4, 1>(4 * static_cast<int>(k), dof == 6 ? j : kDof4Columns[j]);
        Eigen::Vector4d e;
        e << c.cur[k][0].x - c.des[k][0].x, c.cur[k][0].y - c.des[k][0].y, c.cur[k][1].x - c.des[k][1].x,
            c.cur[k][1].y - c.des[k][1].y;
        const Eigen::VectorXd v =
            -c.lambda_per_s * truncatedPseudoInverse(L, ControlParams{}.rank_tolerance) * e;

        vpFeaturePoint s[2], sd[2];
        vpServo task;
        task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
        task.setInteractionMatrixType(vpServo::DESIRED, vpServo::PSEUDO_INVERSE);
        task.setLambda(c.lambda_per_s);
        task.setPseudoInverseThreshold(ControlParams{}.rank_tolerance);
        task.set_cVe(vpVelocityTwistMatrix(toVisp(c.cams[k].cMe)));
        vpMatrix eJe(6, static_cast<unsigned>(dof), 0.0);
        for (unsigned j = 0; j < static_cast<unsigned>(dof); ++j)
          eJe[dof == 6 ? j : static_cast<unsigned>(kDof4Columns[j])][j] = 1;
        task.set_eJe(eJe);
        for (std::size_t i = 0; i < 2; ++i) {
          s[i].buildFrom(c.cur[k][i].x, c.cur[k][i].y, c.cur[k][i].Z_m);
          sd[i].buildFrom(c.des[k][i].x, c.des[k][i].y, c.des[k][i].Z_m);
          task.addFeature(s[i], sd[i]);
        }
        const vpColVector q = task.computeControlLaw();
        worst = std::max(worst, maxDiff(v, q) / std::max(1.0, v.norm()));
      }
  }
  std::cout << "mono: max |v - v_vpServo| / max(1, |v|) = " << worst << "\n";
  EXPECT_LT(worst, kTol);
}

TEST(ViSP, DifferentialAgainstVpServo) {
  std::mt19937 rng(42);
  double worst[2] = {0, 0};
  int rank5 = 0;
  for (int n = 0; n < kConfigurations; ++n) {
    const Config c = randomConfig(rng);
    for (int dof : {4, 6})
      for (InteractionAt at : {InteractionAt::Desired, InteractionAt::Current, InteractionAt::Mean}) {
        const ControlOutput o = projectLaw(c, dof, at);
        ASSERT_EQ(o.state, ControlState::Moving) << "configuration " << n << ": " << o.reason_text;
        const vpColVector v = vispLaw(c, dof, at);
        const double scale = std::max(1.0, o.velocity_unsaturated.norm());
        double d = 0;
        for (unsigned j = 0; j < 6; ++j) d = std::max(d, std::abs(o.velocity_unsaturated(j) - v[j]));
        worst[dof == 6] = std::max(worst[dof == 6], d / scale);
        EXPECT_FALSE(o.saturated);  // the comparison is the law itself
        if (dof == 6 && at != InteractionAt::Mean && o.rank == 5) ++rank5;
      }
  }
  std::cout << "max |v - v_vpServo| / max(1, |v|): 4 dof " << worst[0] << ", 6 dof " << worst[1]
            << "; 6-dof rank 5 in " << rank5 << " of " << 2 * kConfigurations << " desired/current laws\n";
  EXPECT_LT(worst[0], kTol);
  EXPECT_LT(worst[1], kTol);
  // The configurations are consistent (two 3D points): the 6-dof matrix at the desired or
  // the current features has rank 5, so the comparison covers the rank-truncated inverse.
  EXPECT_EQ(rank5, 2 * kConfigurations);
}
#else
TEST(ViSP, DifferentialAgainstVpServo) { GTEST_SKIP() << "ViSP (libvisp-dev) is not installed"; }
#endif

}  // namespace
}  // namespace gw
