#include "polygon/points_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"

namespace gw {

std::vector<cv::Point2d> loadPointsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open points file");
  std::vector<cv::Point2d> pts;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    double x = 0, y = 0;
    std::string rest;
    if (!(s >> x >> y) || (s >> rest) || !std::isfinite(x) || !std::isfinite(y)) {
      std::string shown = line.substr(first);
      if (!shown.empty() && shown.back() == '\r') shown.pop_back();
      throw InputError(
          path, "line " + std::to_string(line_no) + ": expected two numbers 'x y', got '" + shown + "'");
    }
    pts.emplace_back(x, y);
  }
  if (in.bad()) throw InputError(path, "read error");
  if (pts.size() < 3)
    throw InputError(path,
                     "a closed contour needs at least 3 points, the file has " + std::to_string(pts.size()));
  return pts;
}

bool isPointsFileName(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".txt" || ext == ".dat" || ext == ".pts" || ext == ".xy";
}

}  // namespace gw
