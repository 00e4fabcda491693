#pragma once
// Interaction matrices of the image-based visual-servoing law (thesis 6.5.1-6.5.2,
// eq. 6.23-6.31).
//
// SIGN CONVENTION (read this before using the matrices). The thesis writes the
// point interaction matrix (eq. 6.23, 6.30) as
//     L = [ 1/Z  0  -x/Z  -y ;  0  1/Z  -y/Z  x ]          (4 d.o.f.)
// which is the NEGATIVE of the standard point interaction matrix of Chaumette &
// Hutchinson / ViSP (vpFeaturePoint::interaction()). With the thesis sign, the
// screw r_dot of eq. 6.34 is the motion of the SCENE relative to the camera; sent
// literally to the robot as the gripper velocity, the loop diverges. The workbench
// therefore uses the standard convention throughout:
//
//     s_dot = L v_c ,   L = pointInteraction(x, y, Z)  (standard sign)
//     v_c   = cVe v_e  (eq. 6.31: twist transform from gripper frame e to camera c)
//     v_e   = -lambda (L_stacked)^+ (s_bar - s*)   (eq. 6.32-6.35, gripper velocity)
//
// so that, for a static scene, s_dot = -lambda (s_bar - s*) and the error decays
// exponentially at rate lambda. thesisPointInteraction() returns the literal thesis
// matrix for documentation and tests only (it equals -pointInteraction()).
//
// Checked against ViSP 3.5 (tests/control/visp/visp_differential_test.cpp, 1000 seeded
// random stereo configurations each, to 1e-9): pointInteraction() equals
// vpFeaturePoint::interaction() (and -thesisPointInteraction()), twistTransform()
// equals vpVelocityTwistMatrix(cMe), stackedInteraction() equals the stacked
// vpFeaturePoint matrices times each camera's cVe (desired, current, mean), and
// ControlLaw's 4- and 6-d.o.f. velocity equals vpServo's (EYEINHAND_L_cVe_eJe,
// PSEUDO_INVERSE, same gain and singular-value threshold).
//
// Frames: x, y are normalized image coordinates (eq. 6.3-6.4: x = (u-u0)/fx,
// y = (v-v0)/fy, dimensionless), Z the depth of the point in the camera frame (m).
// Velocities: v = (Vx, Vy, Vz [m/s], wx, wy, wz [rad/s]); the 4-d.o.f. subset is
// (Vx, Vy, Vz, wz) (eq. 6.5).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "common/enum_table.hpp"

namespace gw {

using Matrix26 = Eigen::Matrix<double, 2, 6>;
using Matrix66 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// Standard point interaction matrix (2x6, columns Vx,Vy,Vz,wx,wy,wz of the camera):
/// [-1/Z 0 x/Z xy -(1+x^2) y ; 0 -1/Z y/Z 1+y^2 -xy -x]. Equals -(eq. 6.30).
Matrix26 pointInteraction(double x, double y, double Z_m);

/// The literal thesis matrix of eq. 6.30 (its 4-d.o.f. columns 0,1,2,5 are eq. 6.23).
Matrix26 thesisPointInteraction(double x, double y, double Z_m);

/// Twist transformation cVe of eq. 6.31: v_c = cVe v_e with
/// cVe = [cRe  [cte]x cRe ; 0  cRe]. `cMe` maps gripper-frame points to the camera
/// frame (P_c = cRe P_e + cte), i.e. it is the pose of the gripper in the camera frame.
Matrix66 twistTransform(const Eigen::Isometry3d& cMe);

/// Which point the interaction matrix is evaluated at (thesis 6.5.2: "target values",
/// eq. 6.24; the current and mean variants are the usual alternatives).
enum class InteractionAt { Desired, Current, Mean };
inline constexpr auto kInteractionAtTable =
    makeEnumTable<InteractionAt>("interaction_matrix", {{InteractionAt::Desired, "desired"},
                                                        {InteractionAt::Current, "current"},
                                                        {InteractionAt::Mean, "mean"}});
constexpr const auto& enumTable(InteractionAt) { return kInteractionAtTable; }

/// One grasp point as seen by one camera: normalized coords and depth.
struct PointFeature {
  double x = 0, y = 0;  ///< normalized image coordinates (eq. 6.3-6.4)
  double Z_m = 0;       ///< depth in the camera frame
};

/// Columns (into the 6-vector v) kept for the 4-d.o.f. law: Vx, Vy, Vz, wz (eq. 6.5).
inline constexpr std::array<int, 4> kDof4Columns{0, 1, 2, 5};

/// Stacked interaction matrix (eq. 6.25-6.29) of the 8 features
/// s = [x1l y1l x2l y2l x1r y1r x2r y2r] with respect to the GRIPPER velocity v_e
/// (6 columns; take kDof4Columns for the 4-d.o.f. law).
/// current/desired: [camera][point] with camera 0 = left, 1 = right.
/// Mean: 0.5 (L(s) + L(s*)) per point.
Eigen::Matrix<double, 8, 6> stackedInteraction(const std::array<std::array<PointFeature, 2>, 2>& current,
                                               const std::array<std::array<PointFeature, 2>, 2>& desired,
                                               const std::array<Eigen::Isometry3d, 2>& cMe, InteractionAt at);

/// Rank-truncated Moore-Penrose pseudo-inverse by SVD. Singular values below
/// rel_tol * sigma_max are treated as zero; `rank` receives the number kept and
/// `null_dir` (when not null) the right singular vector of the smallest singular
/// value (the least observable motion).
Eigen::MatrixXd truncatedPseudoInverse(const Eigen::MatrixXd& A, double rel_tol, int* rank = nullptr,
                                       Eigen::VectorXd* null_dir = nullptr);

}  // namespace gw
