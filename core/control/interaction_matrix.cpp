#include "control/interaction_matrix.hpp"

#include <Eigen/SVD>

namespace gw {

Matrix26 pointInteraction(double x, double y, double Z_m) {
  Matrix26 L;
  const double iz = 1.0 / Z_m;
  L << -iz, 0, x * iz, x * y, -(1 + x * x), y,  //
      0, -iz, y * iz, 1 + y * y, -x * y, -x;
  return L;
}

Matrix26 thesisPointInteraction(double x, double y, double Z_m) {
  Matrix26 L;
  const double iz = 1.0 / Z_m;
  L << iz, 0, -x * iz, -x * y, 1 + x * x, -y,  //
      0, iz, -y * iz, -1 - y * y, x * y, x;
  return L;
}

Matrix66 twistTransform(const Eigen::Isometry3d& cMe) {
  const Eigen::Matrix3d R = cMe.linear();
  const Eigen::Vector3d t = cMe.translation();
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  Matrix66 V = Matrix66::Zero();
  V.topLeftCorner<3, 3>() = R;
  V.topRightCorner<3, 3>() = tx * R;
  V.bottomRightCorner<3, 3>() = R;
  return V;
}

Eigen::Matrix<double, 8, 6> stackedInteraction(const std::array<std::array<PointFeature, 2>, 2>& current,
                                               const std::array<std::array<PointFeature, 2>, 2>& desired,
                                               const std::array<Eigen::Isometry3d, 2>& cMe,
                                               InteractionAt at) {
  Eigen::Matrix<double, 8, 6> L;
  for (int c = 0; c < 2; ++c) {
    const Matrix66 V = twistTransform(cMe[c]);
    for (int i = 0; i < 2; ++i) {
      const PointFeature& s = current[c][i];
      const PointFeature& d = desired[c][i];
      Matrix26 Lp;
      switch (at) {
        case InteractionAt::Desired:
          Lp = pointInteraction(d.x, d.y, d.Z_m);
          break;
        case InteractionAt::Current:
          Lp = pointInteraction(s.x, s.y, s.Z_m);
          break;
        case InteractionAt::Mean:
          Lp = 0.5 * (pointInteraction(s.x, s.y, s.Z_m) + pointInteraction(d.x, d.y, d.Z_m));
          break;
      }
      L.block<2, 6>(4 * c + 2 * i, 0) = Lp * V;
    }
  }
  return L;
}

Eigen::MatrixXd truncatedPseudoInverse(const Eigen::MatrixXd& A, double rel_tol, int* rank,
                                       Eigen::VectorXd* null_dir) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double smax = sv.size() ? sv(0) : 0.0;
  int r = 0;
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(sv.size());
  for (int i = 0; i < sv.size(); ++i)
    if (smax > 0 && sv(i) > rel_tol * smax) {
      inv(i) = 1.0 / sv(i);
      ++r;
    }
  if (rank) *rank = r;
  if (null_dir) *null_dir = svd.matrixV().col(svd.matrixV().cols() - 1);
  return svd.matrixV().leftCols(sv.size()) * inv.asDiagonal() * svd.matrixU().transpose();
}

}  // namespace gw
