#pragma once
// Vectorized per-point loops of the search's branch and bound (pair_refinement.cpp),
// compiled for baseline x86-64 and AVX2 (common/vector_loop.hpp) without errno and
// floating-point traps (core/grasp/CMakeLists.txt), so that sqrt, divisions and selects
// vectorize.
//  - normalAnglesRad: the signed angle (rad) of each outward normal from a reference
//    direction, by fastAngleDeg (geometry.hpp, error < 1e-3 deg), as the range summaries
//    take it (pair_bound.hpp).
//  - leafLowerBounds: for one point p1 and the points p2 of a leaf range, a lower bound of
//    scorePair() (pair_score.hpp) without Q_gap: the beta angles by fastAngleDeg less twice
//    its error (2e-3 deg) and the quality less 1e-9 (the terms' rounding), so that a pair
//    whose bound does not beat a score cannot beat it exactly (tests/grasp/pair_bound_test.cpp
//    compares it with scorePair on random ranges).

namespace gw::detail {

/// out[i] = signed angle (rad, (-pi, pi]) from (ref_x, ref_y) to (nx[i], ny[i]).
void normalAnglesRad(double ref_x, double ref_y, const double* nx, const double* ny, int n, double* out);

/// The points of a range, structure of arrays (px, unit outward normals, curvature angle
/// deg, flat-run length px).
struct PointArrays {
  const double *x = nullptr, *y = nullptr, *nx = nullptr, *ny = nullptr, *alpha = nullptr, *fit = nullptr;
};

/// The constants of scorePair's formulas (grasp.hpp, grasp_quality.hpp) for one search.
struct LeafConstants {
  double cx = 0, cy = 0;  ///< centroid, px
  double alpha_deg = 160, beta_deg = 10, gamma_px = 25, min_open_px = 0, max_open_px = 1e4;
  double fw_px = 9;  ///< finger width (jaw fit check, Q_jaw)
  bool jaw_check = false, squeezing = true;
  double alpha_norm = 1, beta_norm = 1, gamma_norm = 1;  ///< 1 / the terms' normalisations
  double inv_sqrt_area = 1, inv_gyration = 1, inv_fw = 1, clearance2_px = 10, inv_usable = 1;
  double major_x = 1, major_y = 0, major_lo = -1, major_hi = 1, inv_half = 1;
  double w_alpha = 1, w_beta = 1, w_gamma = 1, w_open = 0, w_torque = 1, w_jaw = 1, w_range = 1, w_ends = 1;
};

/// Lower bounds (failed criteria, quality) of the scores of (p1 = a[i], p2 = b[j]) for
/// j in [0, n) (the failed count as a double): 1000 and 1e300 for coincident points
/// (scorePair's).
void leafLowerBounds(const LeafConstants& k, const PointArrays& a, int i, const PointArrays& b, int n,
                     double* failed, double* quality);

}  // namespace gw::detail
