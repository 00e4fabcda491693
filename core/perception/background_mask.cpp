#include "perception/background_mask.hpp"

#include <opencv2/imgproc.hpp>

namespace gw {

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

bool grabCutRefine(const cv::Mat& image, cv::Mat1b& mask, int iterations, int ring_px) {
  if (image.channels() != 3 || image.depth() != CV_8U || cv::countNonZero(mask) == 0) return false;
  const cv::Rect box = cv::boundingRect(mask);
  const int m = std::max(ring_px * 2, std::max(box.width, box.height) / 5);
  const cv::Rect roi =
      (box + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, mask.cols, mask.rows);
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
