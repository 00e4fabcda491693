#include "grasp/pair_kernels.hpp"

#include <opencv2/core.hpp>

#include "common/vector_loop.hpp"

// The loops use builtins only: a function compiled for another target inlines nothing.
namespace gw::detail {
namespace {

constexpr double kRadToDegK = 180.0 / CV_PI;
constexpr double kDegToRadK = CV_PI / 180.0;

GW_VECTOR_LOOP void anglesKernel(double rx, double ry, const double* __restrict nx,
                                 const double* __restrict ny, int n, double* __restrict out) {
  for (int i = 0; i < n; ++i) {
    const double c = rx * nx[i] + ry * ny[i], s = rx * ny[i] - ry * nx[i];  // dot, cross
    const double as = __builtin_fabs(s), ac = __builtin_fabs(c);
    const bool swap = as > ac;
    const double z = (swap ? ac : as) / (swap ? as : ac), z2 = z * z;
    double t =
        z *
        (0.99997726 +
         z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 + z2 * (0.05265332 - 0.01172120 * z2)))));
    t = swap ? CV_PI / 2 - t : t;
    t = c < 0 ? CV_PI - t : t;
    t = (as == 0) & (ac == 0) ? 0.0 : t;
    const double rad = (t * kRadToDegK) * kDegToRadK;
    out[i] = s < 0 ? -rad : rad;
  }
}

// |angle| (deg) of a vector of dot c and cross s with a direction: fastAngleDeg's operations.
#define GW_FAST_ANGLE_DEG(out, c_in, s_in)                                                               \
  do {                                                                                                   \
    const double c_ = (c_in), as_ = __builtin_fabs(s_in), ac_ = __builtin_fabs(c_);                      \
    const bool swap_ = as_ > ac_;                                                                        \
    const double z_ = (swap_ ? ac_ : as_) / (swap_ ? as_ : ac_), z2_ = z_ * z_;                          \
    double t_ =                                                                                          \
        z_ * (0.99997726 +                                                                               \
              z2_ * (-0.33262347 +                                                                       \
                     z2_ * (0.19354346 + z2_ * (-0.11643287 + z2_ * (0.05265332 - 0.01172120 * z2_))))); \
    t_ = swap_ ? CV_PI / 2 - t_ : t_;                                                                    \
    t_ = c_ < 0 ? CV_PI - t_ : t_;                                                                       \
    out = (as_ == 0) & (ac_ == 0) ? 0.0 : t_ * kRadToDegK;                                               \
  } while (false)

GW_VECTOR_LOOP void leafKernel(const LeafConstants& kc, double x1, double y1, double nx1, double ny1,
                               double a1, double fit1, const double* __restrict x2,
                               const double* __restrict y2, const double* __restrict nx2,
                               const double* __restrict ny2, const double* __restrict a2,
                               const double* __restrict fit2, int n, double* __restrict failed,
                               double* __restrict quality) {
  const LeafConstants k = kc;  // locals: the outputs cannot alias them
  const double sq = k.squeezing ? -1.0 : 1.0, jaw_check = k.jaw_check ? 1.0 : 0.0;
  const double fail1 = (a1 < k.alpha_deg ? 1.0 : 0.0) + (fit1 < k.fw_px ? jaw_check : 0.0);
  const double j1 = 1.0 - fit1 * k.inv_fw, jaw1 = j1 > 0 ? j1 : 0.0;
  for (int j = 0; j < n; ++j) {
    const double dx = x2[j] - x1, dy = y2[j] - y1;
    const double len = __builtin_sqrt(dx * dx + dy * dy);
    const bool ok = len > 0;
    const double inv = 1.0 / (ok ? len : 1.0);
    const double ux = sq * (dx * inv), uy = sq * (dy * inv);  // ideal outward normal at p1
    double b1, b2;                                            // beta_1: from u to n1; beta_2: from -u to n2
    GW_FAST_ANGLE_DEG(b1, ux * nx1 + uy * ny1, ux * ny1 - uy * nx1);
    GW_FAST_ANGLE_DEG(b2, -(ux * nx2[j] + uy * ny2[j]), ux * ny2[j] - uy * nx2[j]);
    b1 = b1 - 2e-3 > 0 ? b1 - 2e-3 : 0.0;
    b2 = b2 - 2e-3 > 0 ? b2 - 2e-3 : 0.0;
    const double gamma = __builtin_fabs(ux * (k.cy - y1) - uy * (k.cx - x1));
    const double f = fail1 + (a2[j] < k.alpha_deg ? 1.0 : 0.0) + (fit2[j] < k.fw_px ? jaw_check : 0.0) +
                     (b1 > k.beta_deg ? 1.0 : 0.0) + (b2 > k.beta_deg ? 1.0 : 0.0) +
                     (gamma > k.gamma_px ? 1.0 : 0.0) + (len < k.min_open_px ? 1.0 : 0.0) +
                     (len > k.max_open_px ? 1.0 : 0.0);
    const double mx = 0.5 * (x1 + x2[j]) - k.cx, my = 0.5 * (y1 + y2[j]) - k.cy;
    const double torque = __builtin_sqrt(mx * mx + my * my) * k.inv_gyration;
    const double j2 = 1.0 - fit2[j] * k.inv_fw;
    const double jaw = 0.5 * (jaw1 + (j2 > 0 ? j2 : 0.0));
    const double range = (len + k.clearance2_px) * k.inv_usable;
    const double s = mx * k.major_x + my * k.major_y;
    const double lo = s - k.major_lo, hi = k.major_hi - s;
    double ends = 1.0 - (lo < hi ? lo : hi) * k.inv_half;
    ends = ends < 0 ? 0.0 : ends;
    ends = ends > 1 ? 1.0 : ends;
    const double q = k.w_alpha * (((180.0 - a1) + (180.0 - a2[j])) * k.alpha_norm) +
                     k.w_beta * ((b1 + b2) * k.beta_norm) + k.w_gamma * (gamma * k.gamma_norm) +
                     k.w_open * (len * k.inv_sqrt_area) + k.w_torque * torque + k.w_jaw * jaw +
                     k.w_range * range + k.w_ends * ends - 1e-9;
    failed[j] = ok ? f : 1000.0;
    quality[j] = ok ? q : 1e300;
  }
}

}  // namespace

void normalAnglesRad(double ref_x, double ref_y, const double* nx, const double* ny, int n, double* out) {
  anglesKernel(ref_x, ref_y, nx, ny, n, out);
}

void leafLowerBounds(const LeafConstants& k, const PointArrays& a, int i, const PointArrays& b, int n,
                     double* failed, double* quality) {
  leafKernel(k, a.x[i], a.y[i], a.nx[i], a.ny[i], a.alpha[i], a.fit[i], b.x, b.y, b.nx, b.ny, b.alpha, b.fit,
             n, failed, quality);
}

}  // namespace gw::detail
