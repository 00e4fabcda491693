#include "evaluation/jacquard_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "common/error.hpp"
#include "common/file_io.hpp"

namespace gw {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool parseNumber(const std::string& field, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(field, &used);
    return used == field.size() && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::vector<DatasetView> listJacquardViews(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder, "not a folder");
  std::vector<DatasetView> views;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const std::string p = it->path().string();
    if (!it->is_regular_file(ec) || !endsWith(p, "_RGB.png")) continue;
    const std::string base = p.substr(0, p.size() - 8);
    DatasetView v;
    v.name = fs::path(base).filename().string();
    v.rgb_path = p;
    v.grasps_path = base + "_grasps.txt";
    if (!fs::is_regular_file(v.grasps_path, ec)) continue;
    if (fs::is_regular_file(base + "_mask.png", ec)) v.mask_path = base + "_mask.png";
    views.push_back(std::move(v));
  }
  if (ec) throw InputError(folder, "cannot list: " + ec.message());
  if (views.empty()) throw InputError(folder, "no Jacquard view (*_RGB.png with *_grasps.txt)");
  std::sort(views.begin(), views.end(),
            [](const DatasetView& a, const DatasetView& b) { return a.rgb_path < b.rgb_path; });
  return views;
}

std::vector<GraspRectangle> readJacquardGrasps(const std::string& path) {
  std::istringstream in(readTextFile(path));
  std::vector<GraspRectangle> out;
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<double> f;
    std::stringstream ls(line);
    std::string field;
    double x = 0;
    while (std::getline(ls, field, ';')) {
      if (!parseNumber(field, x))
        throw InputError(path, "line " + std::to_string(no) + ": '" + field + "' is not a number");
      f.push_back(x);
    }
    if (f.size() != 5)
      throw InputError(path, "line " + std::to_string(no) + ": expected x;y;theta;opening;jaw, got " +
                                 std::to_string(f.size()) + " fields");
    if (f[3] <= 0 || f[4] <= 0)
      throw InputError(path, "line " + std::to_string(no) + ": opening and jaw must be > 0");
    GraspRectangle r;
    r.center_px = {f[0], f[1]};
    r.angle_deg = f[2];
    r.opening_px = f[3];
    r.jaw_px = f[4];
    out.push_back(r);
  }
  if (out.empty()) throw InputError(path, "no grasp in the file");
  return out;
}

}  // namespace gw
