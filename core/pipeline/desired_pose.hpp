#pragma once
// The simulated world's ground truth for one frame: the gripper pose at which the
// tracked grasp reaches its target (thesis 6.4: the positioning task ends when the
// grasp points coincide with the target points). Only a simulated scene knows it.
#include <optional>

#include <Eigen/Geometry>

#include "camera/camera_model.hpp"
#include "pipeline/frame_result.hpp"
#include "simulation/scene.hpp"
#include "target/target_generator.hpp"

namespace gw {

/// The gripper pose wMe* (world frame, m) at which the left-image grasp `left`, back-projected
/// onto the scene's target object plane (depth_m), coincides with the target points
/// `t.target_P_m` of the left camera: a 4-d.o.f. (x, y, z, yaw) solution that assumes no roll or
/// pitch. nullopt without a target object, a valid grasp and target, or when a viewing ray is
/// parallel to the object plane.
std::optional<Eigen::Isometry3d> desiredPose(const Scene& scene, const StereoCalibration& calib,
                                             const Eigen::Isometry3d& wMe, const TargetResult& t,
                                             const ImageGrasp& left);

}  // namespace gw
