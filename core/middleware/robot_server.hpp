#pragma once
// The simulated robot (and optionally the stereo renderer as its camera) as
// extended components (thesis fig. 3.4): kernels RobotActuator (behind a
// CommandGuard) and a head sensor rendering the SimulatedWorld, wrapped by an
// InputProxy (cmd_vel -> "velocity") and an OutputProxy (pose, left, right).
// The program grasp-robot runs it.
//
// Each cycle k: apply the command(s) received, advance the world by dt
// (scene frame_interval_s; not before the first frame), render, publish pose,
// images and status, all stamped with the simulation time t_k = k dt.
//  - real time (default): one cycle per dt of wall-clock time;
//  - lockstep: after publishing frame k, wait for the controller's command
//    answering it (a deterministic loop that equals the in-process one), at most
//    lockstep_wait_s of wall-clock time. The world does not advance while it
//    waits, so a slow controller (a loaded machine) neither moves the robot nor
//    changes the result; a controller silent for lockstep_wait_s trips the
//    watchdog and the robot stops.
// Safety: CommandGuard (refuses NaN / over-limit commands, wall-clock watchdog) behind a
// CommandLease (one controller at a time: the first writer whose command arrives holds
// the robot until the watchdog stops it or its writer is gone; the status names it).
#include <atomic>
#include <iosfwd>
#include <memory>
#include <string>

#include "middleware/dds_entity.hpp"
#include "simulation/scene.hpp"

namespace gw::dds {

struct RobotServerOptions {
  std::string ns = "/robot1";  ///< ROS namespace of the topics (robot_topics.hpp)
  bool camera = true;          ///< publish the rendered stereo images
  bool lockstep = false;
  double watchdog_s = 0.5;      ///< wall clock, no command for this long -> stop
  long max_frames = -1;         ///< stop after this many frames (-1: never)
  double wait_for_peer_s = 10;  ///< before frame 0: wait this long for a controller to match
  double lockstep_wait_s = 30;  ///< lockstep: wait this long (wall clock) for each frame's command
};

class RobotServer {
 public:
  RobotServer(const Participant& p, Scene scene, RobotServerOptions opt);
  ~RobotServer();
  /// Runs until `stop` is set or max_frames; logs state changes to `log`. Returns the frames published.
  long run(const std::atomic<bool>& stop, std::ostream& log);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gw::dds
