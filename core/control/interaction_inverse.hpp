#pragma once
// The pseudo-inverse of the stacked interaction matrix over the controlled d.o.f.
// (thesis 6.5.2, eq. 6.28-6.32), kept between control steps.
//
// With the matrix evaluated at the desired features (eq. 6.24, InteractionAt::Desired, the
// choice of thesis 6.5.2 and of ViSP's EYEINHAND_L_cVe_eJe with the desired interaction) L
// depends only on the target s*, its depths and the camera mounts cMe (the twist transform
// of eq. 6.31 is inside L): it is constant while the target is, so L^+ is computed once per
// target change and each step is the product of a pre-inverted DOF x 8 matrix with the
// feature error (4 x 8 or 6 x 8 multiply-adds). At the current or mean features
// (InteractionAt::Current / Mean) L changes every step and is inverted every step.
// Fixed-size Eigen types throughout: a step allocates nothing.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "control/interaction_matrix.hpp"

namespace gw {

using Vector8 = Eigen::Matrix<double, 8, 1>;

/// Rank-truncated Moore-Penrose pseudo-inverse of an 8 x D matrix (D = 4 or 6) by SVD, as
/// truncatedPseudoInverse() but with fixed-size types: singular values below
/// rel_tol * sigma_max count as zero; `rank` receives the number kept and `null_dir` the right
/// singular vector of the smallest singular value (the least observable motion).
template <int D>
Eigen::Matrix<double, D, 8> truncatedPseudoInverseFixed(const Eigen::Matrix<double, 8, D>& A, double rel_tol,
                                                        int& rank, Eigen::Matrix<double, D, 1>& null_dir);

/// L^+ over the controlled d.o.f. with its rank and least observable motion.
struct InverseInteraction {
  int dof = 4;                                                              ///< 4 (Vx,Vy,Vz,wz) or 6
  Eigen::Matrix<double, 4, 8> pinv4 = Eigen::Matrix<double, 4, 8>::Zero();  ///< dof 4
  Eigen::Matrix<double, 6, 8> pinv6 = Eigen::Matrix<double, 6, 8>::Zero();  ///< dof 6
  int rank = 0;                                                             ///< rank of the 8 x dof matrix
  Vector6 unobservable_motion = Vector6::Zero();  ///< unit gripper screw, zero on uncontrolled d.o.f.

  /// gain * (L^+ e) as a gripper screw (Vx..wz), +0 on the d.o.f. not controlled.
  Vector6 apply(const Vector8& e, double gain) const {
    if (dof == 6) return gain * (pinv6 * e);
    const Eigen::Matrix<double, 4, 1> v = gain * (pinv4 * e);
    Vector6 v6;
    v6 << v(0), v(1), v(2), 0.0, 0.0, v(3);  // kDof4Columns
    return v6;
  }
};

/// The inverse of the last step, recomputed only when what it depends on changed.
class InteractionInverseCache {
 public:
  /// L^+ for these features (camera 0 = left, [camera][point]), mounts, evaluation point,
  /// d.o.f. and tolerance. At InteractionAt::Desired recomputed only when `desired`, a mount,
  /// `dof` or `rel_tol` differ from the last call; otherwise every call.
  const InverseInteraction& update(const std::array<std::array<PointFeature, 2>, 2>& current,
                                   const std::array<std::array<PointFeature, 2>, 2>& desired,
                                   const Eigen::Isometry3d& cMe_left, const Eigen::Isometry3d& cMe_right,
                                   InteractionAt at, int dof, double rel_tol);
  /// Forget the inverse (the next update recomputes it).
  void invalidate() { valid_ = false; }
  /// How many times the SVD ran since construction.
  long inversions() const { return inversions_; }

 private:
  /// Whether L^+ at the desired features was computed for these values (what it depends on).
  bool sameKey(const std::array<std::array<PointFeature, 2>, 2>& desired, const Eigen::Isometry3d& cMe_left,
               const Eigen::Isometry3d& cMe_right, int dof, double rel_tol) const;

  bool valid_ = false;
  std::array<std::array<PointFeature, 2>, 2> key_desired_{};  ///< the key: desired features, mounts,
  std::array<Eigen::Isometry3d, 2> key_cMe_{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  int key_dof_ = 0;     ///< d.o.f.
  double key_tol_ = 0;  ///< and tolerance
  InverseInteraction inv_;
  long inversions_ = 0;
};

}  // namespace gw
