#pragma once
// Ground-truth poses of a rendered sequence (DIR/poses.csv, written by
// `grasp-cli render`, read back by the sequence sources).
//
// Format: a header line, then one line per frame:
//   frame,time_s,x_m,y_m,z_m,qw,qx,qy,qz,yaw_deg
// frame = index from 0 (matching the image NNNNNN.png), time_s = simulated
// time, (x, y, z) = translation of wMe (end-effector in the world, metres),
// q = its rotation as a unit quaternion, yaw_deg = rotation about Z (for
// reading by eye; ignored when reading). Numbers with 17 significant digits.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace gw {

struct PoseRecord {
  int frame = 0;
  double time_s = 0;
  Eigen::Isometry3d wMe = Eigen::Isometry3d::Identity();
};

std::string poseCsvHeader();
std::string poseCsvLine(const PoseRecord& r);
/// Writes header + lines atomically.
void writePoseCsv(const std::string& path, const std::vector<PoseRecord>& records);
/// InputError naming the file and line for a malformed line or header.
std::vector<PoseRecord> readPoseCsv(const std::string& path);

}  // namespace gw
