// grasp-cli servo: the closed loop of thesis fig. 3.5 on a simulated scene, headless.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "common/error.hpp"
#include "options.hpp"
#include "pipeline/engine.hpp"
#include "pipeline/frame_csv.hpp"
#include "pipeline/loop_execution.hpp"
#include "servo_remote.hpp"
#include "simulation/simulated_world.hpp"
#include "target/landmark.hpp"

namespace gw::cli {
namespace {

std::string fmt(double v, int prec = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

struct ServoOptions {
  std::vector<std::string> scenes;
  std::string dof, interaction, csv, calib, start;
  double lambda_per_s = 0.3;
  long frames = 1500, max_stopped = 50;
  bool execute = false;       ///< close the gripper at convergence (servo_execute)
  std::string robot = "sim";  ///< sim: in-process; dds: another process (servo_remote.hpp)
  RemoteOptions remote;
  CLI::Option* lambda_opt = nullptr;
  std::unique_ptr<Engine> engine = std::make_unique<Engine>();
  std::unique_ptr<ParameterOptions> params;
};

/// "x_m,y_m,z_m,yaw_deg" -> the start pose; UsageError when malformed.
Eigen::Isometry3d parseStart(const std::string& text) {
  std::vector<double> v;
  try {
    v = numberList("--start", text);
  } catch (const UsageError&) {
  }
  if (v.size() != 4) throw UsageError("--start expects x_m,y_m,z_m,yaw_deg");
  return poseXyzYaw(v[0], v[1], v[2], v[3] * M_PI / 180);
}

/// Applies the options to the engine (parameters, landmark) and the scene (start pose).
void configure(ServoOptions& opt, Scene& scene) {
  if (!opt.start.empty()) scene.wMe0 = parseStart(opt.start);
  ParameterSet& ps = opt.engine->parameters();
  opt.params->apply(ps);
  if (!opt.dof.empty()) {
    if (opt.dof != "4" && opt.dof != "6") throw UsageError("--dof must be 4 or 6");
    ps.set("control_dof", opt.dof);
  }
  if (opt.lambda_opt->count()) ps.set("lambda_per_s", opt.lambda_per_s);
  if (opt.execute) ps.set("servo_execute", true);
  if (!opt.interaction.empty()) ps.set("interaction_matrix", opt.interaction);
  if (opt.frames <= 0) throw UsageError("--frames must be > 0");
  if (!opt.calib.empty()) {
    auto lm = loadLandmark(opt.calib);
    if (!lm) throw InputError(opt.calib, "has no \"landmark\" section (run grasp-cli landmark first)");
    opt.engine->setLandmark(lm);
  }
  if (opt.robot != "sim" && opt.robot != "dds") throw UsageError("--robot must be sim or dds");
  if (!(opt.remote.stale_s > 0)) throw UsageError("--stale must be > 0 s");
}

void printSummary(const ServoOptions& opt, const Scene& scene, const FrameResult& r, long n, long searches,
                  RemoteServo* remote) {
  const ControlOutput& c = r.control;
  const ParameterSet& ps = opt.engine->parameters();
  std::cout << "scene: " << opt.scenes[0] << " (" << scene.name << "), " << ps.getString("control_dof")
            << " d.o.f., lambda " << ps.getDouble("lambda_per_s") << " 1/s, interaction matrix "
            << ps.getString("interaction_matrix") << "\n";
  const long n_loop = r.execution ? n - 1 : n;  // the last frame shows the closed grasp
  if (c.state == ControlState::Converged)
    std::cout << "result: CONVERGED after " << n_loop << " frames (" << fmt(r.time_s, 4) << " s simulated)\n";
  else if (c.state == ControlState::Stopped)
    std::cout << "result: NOT converged: stopped after " << n << " frames (" << toString(c.reason)
              << "): " << c.reason_text << "\n";
  else
    std::cout << "result: NOT converged within " << n << " frames (still moving)\n";
  std::cout << "final pixel error: " << fmt(c.pixel_error_px, 4)
            << " px (max over the 4 image points), feature error " << fmt(c.error_norm, 4) << "\n";
  if (r.robot.desired_known)
    std::cout << "final pose error: " << fmt(r.robot.position_error_m * 1000, 4) << " mm, yaw "
              << fmt(r.robot.yaw_error_deg, 4) << " deg (ground truth)\n";
  else if (remote)
    std::cout << "final pose error: no ground truth here (remote robot; its pose is below)\n";
  else
    std::cout << "final pose error: unknown (no target was computed)\n";
  std::cout << "grasp searches: " << searches << ", target: " << toString(r.target.status)
            << (r.target.message.empty() ? "" : " (" + r.target.message + ")") << "\n";
  if (r.execution)
    std::cout << "execution: " << executionSummary(*r.execution) << "\n";
  else if (ps.getBool("servo_execute") && c.state != ControlState::Converged)
    std::cout << "execution: not attempted (the servo did not converge)\n";
  if (!c.rank_note.empty()) std::cout << "note: " << c.rank_note << "\n";
  if (!c.dof_warning.empty()) std::cout << "WARNING: " << c.dof_warning << "\n";
  if (remote)
    std::cout << "robot pose (last published): " << remote->lastPose() << "\n";
  else if (r.robot.available)
    std::cout << "robot pose (last frame): " << poseText(r.robot.wMe) << "\n";
}

int runServo(ServoOptions& opt) {
  if (opt.params->listRequested()) {
    opt.params->print(std::cout);
    return 0;
  }
  if (opt.scenes.size() != 1) throw UsageError("expected one scene file");
  Scene scene = loadScene(opt.scenes[0]);
  configure(opt, scene);
  Engine& engine = *opt.engine;
  std::unique_ptr<RemoteServo> remote;
  if (opt.robot == "dds") {
    remote = connectRemoteRobot(engine, scene, opt.remote);
    std::cout << "robot: " << remote->description() << std::endl;
  } else {
    engine.setSource(std::make_unique<SimulatedWorld>(scene));
  }
  FrameCsv csv;
  std::shared_ptr<const FrameResult> r;
  std::string stop_why;
  long n = 0, stopped_run = 0, searches = 0;
  while (n < opt.frames && !engine.finished()) {
    r = engine.step();
    if (!r) break;
    if (remote) stop_why = remote->check().value_or("");
    if (!stop_why.empty()) break;
    ++n;
    searches += r->search_ran ? 1 : 0;
    stopped_run = r->control.state == ControlState::Stopped ? stopped_run + 1 : 0;
    if (!opt.csv.empty()) csv.add(*r);
    if (stopped_run >= opt.max_stopped) break;
    if (remote && r->control_ran && r->control.state == ControlState::Converged) break;
  }
  if (remote) remote->stopRobot();
  if (!opt.csv.empty()) writeOutput(opt.csv, csv.text());
  if (!stop_why.empty()) {
    std::cout << "result: STOPPED after " << n << " frames: " << stop_why << " (zero velocity sent)\n";
    return 1;
  }
  if (!r) {
    std::cout << "servo: no frame was produced\n";
    return 0;
  }
  printSummary(opt, scene, *r, n, searches, remote.get());
  return 0;
}

Runner defineServo(CLI::App& app) {
  auto o = std::make_shared<ServoOptions>();
  app.add_option("SCENE", o->scenes, "the simulated scene (SCENE.json)");
  app.add_option("--dof", o->dof, "controlled degrees of freedom (same as --control_dof)")->type_name("4|6");
  o->lambda_opt = app.add_option("--lambda", o->lambda_per_s, "control gain, 1/s (same as --lambda_per_s)")
                      ->type_name("PER_S")
                      ->check(numberText());
  app.add_option("--interaction", o->interaction, "interaction matrix (same as --interaction_matrix)")
      ->type_name("desired|current|mean");
  app.add_option("--frames", o->frames, "at most N frames (default 1500)")
      ->type_name("N")
      ->check(integerText());
  app.add_option("--max-stopped", o->max_stopped, "end after N frames stopped in a row (default 50)")
      ->type_name("N")
      ->check(integerText());
  app.add_flag("--execute", o->execute,
               "close the gripper when the servo converges (same as --servo_execute true): the object is "
               "squeezed in the simulated scene, the last frame shows it, the summary gives the outcome");
  app.add_option("--csv", o->csv,
                 "write one row per frame (core/pipeline/frame_csv.hpp) to FILE (- for stdout)")
      ->type_name("FILE|-");
  app.add_option("--start", o->start, "start pose of the gripper instead of the scene's")
      ->type_name("x_m,y_m,z_m,yaw_deg");
  app.add_option("--calib", o->calib, "calibration file whose landmark the target generator uses")
      ->type_name("CALIB_WITH_LANDMARK");
  app.add_option(
         "--robot", o->robot,
         "sim: the simulated robot in this process (default); dds: a robot and stereo head in another "
         "process (grasp-robot, or a ROS 2 driver) over DDS; exit 1 when its state goes stale")
      ->type_name("sim|dds");
  app.add_option("--ns", o->remote.ns, "--robot dds: ROS namespace of the robot's topics (default /robot1)")
      ->type_name("/NS");
  app.add_option("--stale", o->remote.stale_s,
                 "--robot dds: stop when the robot's pose is older (default 0.5 s)")
      ->type_name("SECONDS")
      ->check(numberText());
  addSecurityOptions(app, o->remote);
  o->params = std::make_unique<ParameterOptions>(app, o->engine->parameters().specs());
  return [o] { return runServo(*o); };
}

const Registration servoCommand{
    "servo",
    "closed-loop visual servoing on a simulated scene (robot in-process, or over DDS with "
    "--robot dds); prints a "
    "summary, CSV one row per frame",
    &defineServo};

}  // namespace
}  // namespace gw::cli
