#include "sources/pose_csv.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/geometry.hpp"

namespace gw {

std::string poseCsvHeader() { return "frame,time_s,x_m,y_m,z_m,qw,qx,qy,qz,yaw_deg"; }

std::string poseCsvLine(const PoseRecord& r) {
  const Eigen::Quaterniond q(r.wMe.linear());
  const Eigen::Vector3d t = r.wMe.translation();
  const double yaw = std::atan2(r.wMe.linear()(1, 0), r.wMe.linear()(0, 0)) * kRadToDeg;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.10g", r.frame,
                r.time_s, t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(), yaw);
  return buf;
}

void writePoseCsv(const std::string& path, const std::vector<PoseRecord>& records) {
  std::ostringstream out;
  out << poseCsvHeader() << '\n';
  for (const auto& r : records) out << poseCsvLine(r) << '\n';
  writeFileAtomic(path, out.str());
}

std::vector<PoseRecord> readPoseCsv(const std::string& path) {
  std::istringstream in(readTextFile(path));
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "empty pose file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("frame,time_s,x_m,y_m,z_m,qw,qx,qy,qz", 0) != 0)
    throw InputError(path, "line 1: expected the header \"" + poseCsvHeader() + "\"");
  std::vector<PoseRecord> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw InputError(path, "line " + std::to_string(lineno) + ": \"" + cell + "\" is not a number");
      }
    }
    if (v.size() < 9)
      throw InputError(path, "line " + std::to_string(lineno) + ": expected at least 9 columns");
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(path, "line " + std::to_string(lineno) + ": non-finite value");
    PoseRecord r;
    r.frame = static_cast<int>(v[0]);
    if (r.frame < 0 || r.frame != v[0])
      throw InputError(path, "line " + std::to_string(lineno) + ": bad frame index");
    r.time_s = v[1];
    Eigen::Quaterniond q(v[5], v[6], v[7], v[8]);
    if (q.norm() < 1e-9) throw InputError(path, "line " + std::to_string(lineno) + ": zero quaternion");
    r.wMe = Eigen::Isometry3d::Identity();
    r.wMe.linear() = q.normalized().toRotationMatrix();
    r.wMe.translation() = Eigen::Vector3d(v[2], v[3], v[4]);
    out.push_back(r);
  }
  return out;
}

}  // namespace gw
