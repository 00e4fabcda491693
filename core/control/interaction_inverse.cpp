#include "control/interaction_inverse.hpp"

#include <Eigen/SVD>
#include <algorithm>

namespace gw {

template <int D>
Eigen::Matrix<double, D, 8> truncatedPseudoInverseFixed(const Eigen::Matrix<double, 8, D>& A, double rel_tol,
                                                        int& rank, Eigen::Matrix<double, D, 1>& null_dir) {
  // Fixed-size SVD: full U (thin U needs dynamic columns); its first D columns are the thin U.
  Eigen::JacobiSVD<Eigen::Matrix<double, 8, D>> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<double, D, 1>& sv = svd.singularValues();
  const double smax = sv(0);
  Eigen::Matrix<double, D, 1> inv = Eigen::Matrix<double, D, 1>::Zero();
  rank = 0;
  for (int i = 0; i < D; ++i)
    if (smax > 0 && sv(i) > rel_tol * smax) {
      inv(i) = 1.0 / sv(i);
      ++rank;
    }
  null_dir = svd.matrixV().col(D - 1);
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().template leftCols<D>().transpose();
}

template Eigen::Matrix<double, 4, 8> truncatedPseudoInverseFixed<4>(const Eigen::Matrix<double, 8, 4>&,
                                                                    double, int&,
                                                                    Eigen::Matrix<double, 4, 1>&);
template Eigen::Matrix<double, 6, 8> truncatedPseudoInverseFixed<6>(const Eigen::Matrix<double, 8, 6>&,
                                                                    double, int&,
                                                                    Eigen::Matrix<double, 6, 1>&);

bool InteractionInverseCache::sameKey(const std::array<std::array<PointFeature, 2>, 2>& desired,
                                      const Eigen::Isometry3d& cMe_left, const Eigen::Isometry3d& cMe_right,
                                      int dof, double rel_tol) const {
  const Eigen::Isometry3d* cMe[2] = {&cMe_left, &cMe_right};
  if (dof != key_dof_ || rel_tol != key_tol_) return false;
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < 2; ++i) {
      const PointFeature &a = desired[c][i], &b = key_desired_[c][i];
      if (a.x != b.x || a.y != b.y || a.Z_m != b.Z_m) return false;
    }
    if (cMe[c]->matrix() != key_cMe_[c].matrix()) return false;
  }
  return true;
}

const InverseInteraction& InteractionInverseCache::update(
    const std::array<std::array<PointFeature, 2>, 2>& current,
    const std::array<std::array<PointFeature, 2>, 2>& desired, const Eigen::Isometry3d& cMe_left,
    const Eigen::Isometry3d& cMe_right, InteractionAt at, int dof, double rel_tol) {
  if (at == InteractionAt::Desired) {
    if (valid_ && sameKey(desired, cMe_left, cMe_right, dof, rel_tol)) return inv_;
    key_desired_ = desired, key_cMe_ = {cMe_left, cMe_right}, key_dof_ = dof, key_tol_ = rel_tol;
  }
  valid_ = at == InteractionAt::Desired;
  ++inversions_;
  const Eigen::Matrix<double, 8, 6> L6 = stackedInteraction(current, desired, {cMe_left, cMe_right}, at);
  inv_.dof = dof;
  inv_.unobservable_motion.setZero();
  if (dof == 6) {
    Vector6 null_dir;
    inv_.pinv6 = truncatedPseudoInverseFixed<6>(L6, rel_tol, inv_.rank, null_dir);
    inv_.unobservable_motion = null_dir;
  } else {
    Eigen::Matrix<double, 8, 4> L4;
    for (int k = 0; k < 4; ++k) L4.col(k) = L6.col(kDof4Columns[k]);
    Eigen::Matrix<double, 4, 1> null_dir;
    inv_.pinv4 = truncatedPseudoInverseFixed<4>(L4, rel_tol, inv_.rank, null_dir);
    for (int k = 0; k < 4; ++k) inv_.unobservable_motion(kDof4Columns[k]) = null_dir(k);
  }
  return inv_;
}

}  // namespace gw
