#pragma once
// The simulated world's ground truth for a frame: the gripper pose wMe and the
// desired pose wMe* at which the tracked grasp points coincide with their targets.
#include <optional>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "pipeline/frame_result.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {

/// The gripper pose at which the tracked grasp points (the left-image grasp
/// back-projected onto the object plane) coincide with the target points:
/// 4-d.o.f. (x, y, z, yaw) solution, assumes no roll/pitch. std::nullopt
/// without a target object, a valid grasp or a valid target.
std::optional<Eigen::Isometry3d> desiredPose(const Scene& scene, const StereoCalibration& calib,
                                             const Eigen::Isometry3d& wMe, const TargetResult& t,
                                             const ImageGrasp& left);

/// Fills r.robot: wMe (the frame's truth, else the robot's pose), and, when a target was
/// computed this frame, wMe* (kept in `wMe_star` for the frames that follow) with the
/// position error (m) and the yaw error (deg, (-180, 180]); NaN while wMe* is unknown.
void fillGroundTruth(FrameResult& r, const SimulatedWorld& world, const StereoCalibration& calib,
                     const StereoFrame& f, std::optional<Eigen::Isometry3d>& wMe_star);

}  // namespace gw
