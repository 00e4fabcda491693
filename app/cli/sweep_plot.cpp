#include "sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/opencv_io.hpp"
#include "simulation/scene.hpp"

namespace gw::cli {
namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225);
const cv::Scalar kColours[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214}, {189, 103, 148}};

std::string tickLabel(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// One plot area inside `r` of `img`, data range [x0, x1] x [y0, y1].
struct Panel {
  cv::Mat& img;
  cv::Rect r;
  double x0, x1, y0, y1;

  cv::Point at(double x, double y) const {
    const double u = (x1 > x0) ? (x - x0) / (x1 - x0) : 0.5, v = (y1 > y0) ? (y - y0) / (y1 - y0) : 0.5;
    return {r.x + static_cast<int>(std::lround(u * r.width)),
            r.y + r.height - static_cast<int>(std::lround(v * r.height))};
  }
  void axes(const std::string& title, const std::string& xlabel, const std::string& ylabel) const {
    for (int i = 0; i <= 4; ++i) {
      const double x = x0 + (x1 - x0) * i / 4, y = y0 + (y1 - y0) * i / 4;
      cv::line(img, at(x, y0), at(x, y1), kGrid);
      cv::line(img, at(x0, y), at(x1, y), kGrid);
      cv::putText(img, tickLabel(x), at(x, y0) + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk);
      cv::putText(img, tickLabel(y), at(x0, y) + cv::Point(-42, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk);
    }
    cv::rectangle(img, r, kInk);
    cv::putText(img, title, {r.x, r.y - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInk, 1, cv::LINE_AA);
    cv::putText(img, xlabel, {r.x + r.width / 2 - 40, r.y + r.height + 38}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                kInk);
    cv::putText(img, ylabel, {r.x - 45, r.y - 2 + r.height + 56}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk);
  }
  void legend(int i, const std::string& text, const cv::Scalar& c) const {
    const cv::Point p(r.x + r.width - 150, r.y + 18 + 18 * i);
    cv::rectangle(img, {p.x, p.y - 9, 12, 10}, c, cv::FILLED);
    cv::putText(img, text, p + cv::Point(18, 0), cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  }
};

std::pair<double, double> range(const std::vector<double>& v) {
  if (v.empty()) return {0, 1};
  const auto [a, b] = std::minmax_element(v.begin(), v.end());
  return *a == *b ? std::pair<double, double>{*a - 1, *b + 1} : std::pair<double, double>{*a, *b};
}

void savePng(const std::string& path, const cv::Mat& img) {
  std::vector<uchar> bytes;
  if (!encodeImageBytes(".png", img, bytes)) throw InputError(path, "cannot encode the plot as PNG");
  writeFileAtomic(path, std::string(bytes.begin(), bytes.end()));
}

/// Lines of y(noise) per group (lambda or blur); `value` in [0, y_max].
template <class Row, class Key, class Val>
void ratePanel(const Panel& p, const std::vector<Row>& rows, const std::vector<double>& groups, Key key,
               Val value, const std::string& group_name) {
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const cv::Scalar c = kColours[g % 5];
    cv::Point prev(-1, -1);
    for (const Row& r : rows) {
      if (key(r) != groups[g] || !std::isfinite(value(r))) continue;
      const cv::Point q = p.at(r.noise_gray, value(r));
      if (prev.x >= 0) cv::line(p.img, prev, q, c, 2, cv::LINE_AA);
      cv::circle(p.img, q, 4, c, cv::FILLED, cv::LINE_AA);
      prev = q;
    }
    p.legend(static_cast<int>(g), group_name + " " + tickLabel(groups[g]), c);
  }
}

}  // namespace

void writeRobustnessPng(const std::string& path, const RobustnessOptions& o,
                        const std::vector<RobustnessSetting>& table, const std::vector<SweepRun>& runs) {
  cv::Mat img(500, 1500, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto [n0, n1] = range(o.noise_gray);
  Panel rate{img, {70, 50, 400, 370}, n0, n1, 0, 100};
  rate.axes("convergence rate vs image noise", "noise sigma (gray levels)", "converged %");
  ratePanel(
      rate, table, o.lambdas_per_s, [](const RobustnessSetting& s) { return s.lambda_per_s; },
      [](const RobustnessSetting& s) { return 100 * s.convergence_rate; }, "lambda");

  std::vector<double> frames;
  for (const SweepRun& r : runs)
    if (r.outcome == SweepOutcome::Converged) frames.push_back(r.frames);
  const auto [f0, f1] = range(frames);
  constexpr int kBins = 20;
  std::vector<int> bins(kBins, 0);
  for (double f : frames) ++bins[std::min(kBins - 1, static_cast<int>((f - f0) / (f1 - f0) * kBins))];
  const int top = std::max(1, *std::max_element(bins.begin(), bins.end()));
  Panel hist{img, {570, 50, 400, 370}, f0, f1, 0, static_cast<double>(top)};
  hist.axes("frames to converge (" + std::to_string(frames.size()) + " converged runs)", "frames", "runs");
  for (int b = 0; b < kBins; ++b)
    if (bins[b] > 0)
      cv::rectangle(img, hist.at(f0 + (f1 - f0) * b / kBins, bins[b]),
                    hist.at(f0 + (f1 - f0) * (b + 1) / kBins, 0), kColours[0], cv::FILLED);

  const double rx = std::max(o.range_x_m, 1e-3) * 1000, ry = std::max(o.range_y_m, 1e-3) * 1000;
  Panel starts{img, {1070, 50, 370, 370}, -rx, rx, -ry, ry};
  starts.axes("start poses by outcome", "start x offset (mm)", "y offset (mm)");
  const Eigen::Vector3d t0 = loadScene(o.scene_path).wMe0.translation();  // offsets from the scene's start
  for (const SweepRun& r : runs)
    cv::circle(img, starts.at((r.c.start_x_m - t0.x()) * 1000, (r.c.start_y_m - t0.y()) * 1000), 4,
               kColours[static_cast<int>(r.outcome) % 5], cv::FILLED, cv::LINE_AA);
  for (int k = 0; k < 4; ++k) starts.legend(k, toString(static_cast<SweepOutcome>(k)), kColours[k]);
  savePng(path, img);
}

void writeSearchPng(const std::string& path, const SearchRobustnessOptions& o,
                    const std::vector<SearchSetting>& table) {
  cv::Mat img(500, 1000, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto [n0, n1] = range(o.noise_gray);
  Panel rate{img, {70, 50, 380, 370}, n0, n1, 0, 100};
  rate.axes("grasp search success vs noise", "noise sigma (gray levels)", "stable grasp %");
  ratePanel(
      rate, table, o.blur_px, [](const SearchSetting& s) { return s.blur_px; },
      [](const SearchSetting& s) { return 100 * s.success_rate; }, "blur px");
  double qmax = 0.1;
  for (const SearchSetting& s : table)
    if (std::isfinite(s.quality_median)) qmax = std::max(qmax, s.quality_median * 1.1);
  Panel q{img, {570, 50, 380, 370}, n0, n1, 0, qmax};
  q.axes("median quality of the selected grasp (0 = best)", "noise sigma (gray levels)", "quality");
  ratePanel(
      q, table, o.blur_px, [](const SearchSetting& s) { return s.blur_px; },
      [](const SearchSetting& s) { return s.quality_median; }, "blur px");
  savePng(path, img);
}

}  // namespace gw::cli
