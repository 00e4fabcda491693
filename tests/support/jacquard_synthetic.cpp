#include "support/jacquard_synthetic.hpp"

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/test_support.hpp"

namespace gw::test {

void writeBarView(const std::string& dir, int i) {
  const std::string base = dir + "/" + std::to_string(i) + "_bar";
  cv::Mat3b rgb(300, 400, cv::Vec3b(170, 170, 170));
  cv::Mat noise(rgb.size(), CV_16SC3);
  cv::RNG rng(1234 + i);
  rng.fill(noise, cv::RNG::NORMAL, 0, 4);
  cv::Mat3s tmp;
  rgb.convertTo(tmp, CV_16S);
  tmp += noise;
  tmp.convertTo(rgb, CV_8U);
  const cv::Point2d c(200 + 10 * i, 150);
  cv::Mat1b mask = drawPolygon(rgb.size(), rotatedRect(c, 200, 30, 0));
  rgb.setTo(cv::Scalar(235, 235, 235), mask);
  cv::imwrite(base + "_RGB.png", rgb);
  cv::imwrite(base + "_mask.png", mask);
  std::ofstream g(base + "_grasps.txt");
  for (int dx = -50; dx <= 50; dx += 10) g << c.x + dx << ";" << c.y << ";-90;40;20\n";
}

std::string barDataset(int views) {
  const std::string dir = tempDir();
  for (int i = 0; i < views; ++i) writeBarView(dir, i);
  return dir;
}

}  // namespace gw::test
