#include "simulation/stereo_renderer.hpp"

#include "common/param_table.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "simulation/polygon_raster.hpp"

namespace gw {

const ParamTable<RenderSettings>& RenderSettings::table() {
  using F = ParamFields<RenderSettings>;
  using R = RenderSettings;
  using FS = FingerSettings;
  auto finger = [](auto member) {
    return [member](auto& s) -> auto& { return s.fingers.*member; };
  };
  static const ParamTable<RenderSettings> t(
      "simulation",
      {
          F::real("sim_background_gray", &R::background_gray, 0, 255, "gray",
                  "gray level of the empty plane"),
          F::real("sim_gradient_u", &R::gradient_u, -2, 2, "",
                  "relative illumination change across the image width"),
          F::real("sim_gradient_v", &R::gradient_v, -2, 2, "",
                  "relative illumination change across the image height"),
          F::real("sim_vignetting", &R::vignetting, 0, 1, "",
                  "relative illumination loss at the image corners"),
          F::real("sim_blur_sigma_px", &R::blur_sigma_px, 0, 20, "px", "optical blur (Gaussian sigma)"),
          F::real("sim_noise_sigma_gray", &R::noise_sigma_gray, 0, 100, "gray",
                  "sensor noise standard deviation"),
          F::integer("sim_seed", &R::seed, 0, 2147483647, "", "seed of the sensor noise"),
          F::boolean("sim_fingers_visible", finger(&FS::visible), "draw the finger tips in the images"),
          F::real("sim_finger_opening_m", finger(&FS::opening_m), 0, 1, "m",
                  "distance between the finger centres"),
          F::real("sim_finger_width_m", finger(&FS::width_m), 0.0001, 1, "m", "finger tip width (along X_e)"),
          F::real("sim_finger_length_m", finger(&FS::length_m), 0.0001, 1, "m",
                  "finger tip length (along Y_e)"),
          F::real("sim_finger_offset_y_m", finger(&FS::offset_y_m), -1, 1, "m",
                  "finger tip centre along Y_e"),
          F::real("sim_finger_tip_z_m", finger(&FS::tip_z_m), -1, 1, "m", "finger tip plane Z_e"),
          F::real("sim_finger_gray", finger(&FS::gray), 0, 255, "gray", "finger gray level"),
      });
  return t;
}

std::vector<ParamSpec> RenderSettings::specs() { return table().specs(); }
RenderSettings RenderSettings::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void RenderSettings::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

StereoRenderer::StereoRenderer(const StereoCalibration& calib, const RenderSettings& s)
    : calib_(calib), settings_(s) {
  for (CameraSide side : {CameraSide::Left, CameraSide::Right}) {
    const CameraIntrinsics& cam = calib_.camera(side);
    PerCamera& pc = cams_[side == CameraSide::Left ? 0 : 1];
    const int W = cam.width_px, H = cam.height_px;
    pc.gain.create(H, W);
    const double cx = (W - 1) / 2.0, cy = (H - 1) / 2.0;
    const double r2max = cx * cx + cy * cy + 1e-12;
    for (int v = 0; v < H; ++v) {
      float* g = pc.gain.ptr<float>(v);
      for (int u = 0; u < W; ++u) {
        const double r2 = ((u - cx) * (u - cx) + (v - cy) * (v - cy)) / r2max;
        g[u] = static_cast<float>(std::max(0.0, 1.0 + s.gradient_u * (u - cam.u0_px) / W +
                                                    s.gradient_v * (v - cam.v0_px) / H - s.vignetting * r2));
      }
    }
    cv::Mat1f bg = pc.gain * static_cast<float>(s.background_gray);
    bg.convertTo(pc.background, CV_8U);
    if (s.fingers.visible) {
      const FingerSettings& f = s.fingers;
      const Eigen::Isometry3d cMe = calib_.mount(side).cMe();
      for (double sx : {-1.0, 1.0}) {
        const double xc = sx * f.opening_m / 2;
        Ring2d ring;
        bool ok = true;
        for (auto [dx, dy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
          const Eigen::Vector3d P_e(xc + dx * f.width_m / 2, f.offset_y_m + dy * f.length_m / 2, f.tip_z_m);
          auto p = project(cam, cMe * P_e);
          if (!p)
            ok = false;
          else
            ring.push_back(*p);
        }
        if (ok) pc.finger_rings.push_back({ring});
      }
    }
    if (s.noise_sigma_gray > 0) {
      cv::RNG rng(s.seed * 2654435761ULL + (side == CameraSide::Left ? 17 : 91));
      cv::Mat1f n(H + kNoisePad, W + kNoisePad);
      rng.fill(n, cv::RNG::NORMAL, 0.0, s.noise_sigma_gray);
      cv::Mat1f pos = cv::max(n, 0.0f), neg = cv::max(-n, 0.0f);
      pos.convertTo(pc.noise_pos, CV_8U);  // rounds, saturates
      neg.convertTo(pc.noise_neg, CV_8U);
    }
  }
}

Eigen::Isometry3d StereoRenderer::cameraPose(CameraSide side, const Eigen::Isometry3d& wMe) const {
  return wMe * calib_.mount(side).eMc();
}

cv::Mat1b StereoRenderer::render(CameraSide side, const std::vector<PlanarObject>& objects,
                                 const Eigen::Isometry3d& wMe, std::uint64_t frame_index) const {
  const PerCamera& pc = cams_[side == CameraSide::Left ? 0 : 1];
  const CameraIntrinsics& cam = calib_.camera(side);
  const Eigen::Isometry3d wMc = cameraPose(side, wMe);
  const Eigen::Isometry3d cMw = wMc.inverse();
  cv::Mat img = pc.background.clone();

  // Painter's order: farthest object plane first.
  std::vector<std::pair<double, const PlanarObject*>> order;
  order.reserve(objects.size());
  for (const auto& o : objects) order.emplace_back((cMw * o.wMo().translation()).z(), &o);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  const cv::Size size = cam.imageSize();
  std::vector<cv::Rect> painted;  // painted regions
  auto paint = [&](const std::vector<Ring2d>& rings, double gray, const PlanarObject* textured) {
    const Coverage cov = rasterizeCoverage(rings, size);
    if (cov.empty()) return;
    if (textured) {
      // Texture pixels -> image pixels of the roi: shift * H(object -> image) * inv(texture_from_object).
      const Eigen::Matrix3d Hio = objectToImageHomography(*textured, wMc, cam);
      cv::Matx33d H;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) H(i, j) = Hio(i, j);
      const cv::Matx33d shift(1, 0, -cov.roi.x, 0, 1, -cov.roi.y, 0, 0, 1);
      const cv::Matx33d M = shift * H * textured->texture_from_object.inv();
      cv::Mat values;
      cv::warpPerspective(textured->texture, values, M, cov.roi.size(), cv::INTER_LINEAR,
                          cv::BORDER_REPLICATE);
      compositeCoverage(img, cov, values, pc.gain);
    } else {
      compositeCoverage(img, cov, gray, pc.gain);
    }
    painted.push_back(cov.roi);
  };
  for (const auto& [z, o] : order) {
    auto rings = projectObject(*o, wMc, cam);
    if (!rings) continue;  // (partly) behind the camera: not visible
    paint(*rings, o->gray, o->texture.empty() ? nullptr : o);
  }
  for (const auto& fr : pc.finger_rings) paint(fr, settings_.fingers.gray, nullptr);

  if (settings_.blur_sigma_px > 0 && !painted.empty()) {
    // Blur only where something was painted (plus the kernel radius): a
    // symmetric kernel leaves the smooth background unchanged (exactly for the
    // linear gradient, to ~1e-3 gray for the vignetting), and it is 3-5x faster.
    const int ksize = cvRound(settings_.blur_sigma_px * 3 * 2 + 1) | 1;  // OpenCV's choice for 8-bit images
    const int r = ksize / 2 + 1;
    const cv::Rect image_rect(0, 0, img.cols, img.rows);
    std::vector<cv::Rect> zones;
    for (const cv::Rect& p : painted)
      zones.push_back((p + cv::Size(2 * r, 2 * r) - cv::Point(r, r)) & image_rect);
    // Merge overlapping zones so that no pixel is blurred twice.
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t i = 0; i < zones.size() && !merged; ++i)
        for (std::size_t j = i + 1; j < zones.size() && !merged; ++j)
          if ((zones[i] & zones[j]).area() > 0) {
            zones[i] |= zones[j];
            zones.erase(zones.begin() + static_cast<std::ptrdiff_t>(j));
            merged = true;
          }
    }
    for (const cv::Rect& z : zones) {
      cv::Mat sub = img(z);
      cv::GaussianBlur(sub, sub, cv::Size(ksize, ksize), settings_.blur_sigma_px);
    }
  }
  if (!pc.noise_pos.empty()) {
    cv::RNG rng(settings_.seed * 0x9E3779B97F4A7C15ULL + frame_index * 2 +
                (side == CameraSide::Left ? 0 : 1));
    const int ox = rng.uniform(0, kNoisePad + 1), oy = rng.uniform(0, kNoisePad + 1);
    const cv::Rect win(ox, oy, img.cols, img.rows);
    cv::add(img, pc.noise_pos(win), img);
    cv::subtract(img, pc.noise_neg(win), img);
  }
  return img;
}

}  // namespace gw
