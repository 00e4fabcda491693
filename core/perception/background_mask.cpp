#include "perception/background_mask.hpp"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace gw {

namespace {
constexpr std::uint64_t kGrabCutRngState = 0x5EED6B0FULL;  ///< grabCutRefine()'s fixed RNG state
}  // namespace

void morphClean(cv::Mat1b& mask, int r) {
  if (r <= 0 || mask.empty()) return;
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, k);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, k);
}

cv::Mat1f gradientMagnitude(const cv::Mat& image) {
  cv::Mat1b gray;
  convertToGray8(image, gray);
  cv::Mat1f gx, gy, mag;
  cv::Sobel(gray, gx, CV_32F, 1, 0);
  cv::Sobel(gray, gy, CV_32F, 0, 1);
  mag = (cv::abs(gx) + cv::abs(gy)) * 0.125;
  return mag;
}

double objectScore(const cv::Mat1b& mask, const cv::Mat1f& gradient) {
  if (mask.empty() || gradient.size() != mask.size()) return 0.0;
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask.clone(), outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  double best_area = 0;
  const std::vector<cv::Point>* best = nullptr;
  for (const auto& o : outlines) {
    const double a = cv::contourArea(o);
    if (!best || a > best_area) best_area = a, best = &o;
  }
  if (!best || best->empty()) return 0.0;
  double g = 0;
  for (const cv::Point& p : *best) g += gradient(p);
  return best_area * g / static_cast<double>(best->size());
}

int dropSmallCores(cv::Mat1b& mask, const cv::Mat1f& distance, double min_area_px2) {
  if (mask.empty() || distance.size() != mask.size() || min_area_px2 <= 0) return 0;
  cv::Mat1i labels;
  const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  if (n <= 1) return 0;
  std::vector<std::vector<float>> values(static_cast<std::size_t>(n));
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u)
      if (const int l = labels(v, u); l > 0) values[static_cast<std::size_t>(l)].push_back(distance(v, u));
  std::vector<char> drop(static_cast<std::size_t>(n), 0);
  int removed = 0;
  for (std::size_t l = 1; l < values.size(); ++l) {
    std::vector<float>& d = values[l];
    if (static_cast<double>(d.size()) >= 4 * min_area_px2) continue;  // large enough whatever its contrast
    const auto k = static_cast<long>(0.9 * static_cast<double>(d.size() - 1));
    std::nth_element(d.begin(), d.begin() + k, d.end());
    const float half = 0.5f * d[static_cast<std::size_t>(k)];
    const auto core = std::count_if(d.begin(), d.end(), [half](float x) { return x >= half; });
    if (static_cast<double>(core) < min_area_px2) drop[l] = 1, ++removed;
  }
  if (removed == 0) return 0;
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u)
      if (drop[static_cast<std::size_t>(labels(v, u))]) mask(v, u) = 0;
  return removed;
}

int placeEdgesAtHalfContrast(cv::Mat1b& mask, const cv::Mat1f& distance, int reach_px) {
  if (reach_px <= 0 || mask.empty() || distance.size() != mask.size()) return 0;
  const cv::Mat k =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * reach_px + 1, 2 * reach_px + 1));
  cv::Mat1f inside(mask.size(), 0.0f);
  distance.copyTo(inside, mask);
  cv::Mat1f local;
  cv::dilate(inside, local, k);  // the local object contrast
  cv::Mat1b deep;
  cv::erode(mask, deep, k, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  int removed = 0;
  for (int v = 0; v < mask.rows; ++v) {
    uchar* m = mask.ptr<uchar>(v);
    const uchar* d = deep.ptr<uchar>(v);
    const float* x = distance.ptr<float>(v);
    const float* c = local.ptr<float>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (m[u] && !d[u] && x[u] < 0.5f * c[u]) m[u] = 0, ++removed;
  }
  return removed;
}

cv::Rect grabCutRegion(const cv::Mat1b& mask, int ring_px) {
  if (mask.empty() || cv::countNonZero(mask) == 0) return {};
  const cv::Rect box = cv::boundingRect(mask);
  const int m = std::max(ring_px * 2, std::max(box.width, box.height) / 5);
  return (box + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, mask.cols, mask.rows);
}

bool grabCutRefine(const cv::Mat& image, cv::Mat1b& mask, int iterations, int ring_px) {
  if (image.channels() != 3 || image.depth() != CV_8U || cv::countNonZero(mask) == 0) return false;
  const cv::Rect roi = grabCutRegion(mask, ring_px);
  const cv::Mat1b sub = mask(roi);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * ring_px + 1, 2 * ring_px + 1));
  cv::Mat1b sure, ring;
  cv::erode(sub, sure, k);
  cv::dilate(sub, ring, k, cv::Point(-1, -1), 2);
  cv::Mat1b gc(roi.size(), static_cast<uchar>(cv::GC_BGD));
  gc.setTo(cv::GC_PR_BGD, ring);
  gc.setTo(cv::GC_PR_FGD, sub);
  gc.setTo(cv::GC_FGD, sure);
  cv::Mat bgd, fgd;
  try {
    // GrabCut seeds its colour models with k-means on the thread's cv::theRNG(): a fixed state
    // makes the result the same whichever views this thread ran before (eval --jobs).
    struct RngState {
      std::uint64_t saved = cv::theRNG().state;
      RngState() { cv::theRNG().state = kGrabCutRngState; }
      ~RngState() { cv::theRNG().state = saved; }
    } fixed;
    cv::grabCut(image(roi), gc, cv::Rect(), bgd, fgd, std::max(1, iterations), cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception&) {
    return false;
  }
  const cv::Mat1b fg = (gc == cv::GC_FGD) | (gc == cv::GC_PR_FGD);
  mask.setTo(0);
  fg.copyTo(mask(roi));
  return true;
}

}  // namespace gw
