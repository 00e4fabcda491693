// grasp-cli servo: the closed loop of thesis fig. 3.5 on a simulated scene, headless.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "common/error.hpp"
#include "pipeline/engine.hpp"
#include "simulation/simulated_world.hpp"
#include "target/landmark.hpp"

namespace gw::cli {
namespace {

std::string fmt(double v, int prec = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

const char* kHeader =
    "time_s,x1l,y1l,x2l,y2l,x1r,y1r,x2r,y2r,x1l_star,y1l_star,x2l_star,y2l_star,x1r_star,y1r_star,x2r_star,"
    "y2r_star,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps,error_norm,pixel_error_px,control_state,"
    "stop_reason,tracking_left,tracking_right,position_error_m,yaw_error_deg\n";

std::string csvQuote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

int runServo(const Args& args) {
  const Options opt(
      args, {},
      {"dof", "lambda", "frames", "csv", "interaction", "calib", "params", "param", "start", "max-stopped"});
  if (opt.positional().size() != 1) throw UsageError("expected one scene file");
  const std::string scene_path = opt.positional()[0];
  Scene scene = loadScene(scene_path);
  if (opt.has("start")) {  // x_m,y_m,z_m,yaw_deg
    double x = 0, y = 0, z = 0, yaw = 0;
    char extra = 0;
    if (std::sscanf(opt.get("start").c_str(), "%lf,%lf,%lf,%lf%c", &x, &y, &z, &yaw, &extra) != 4)
      throw UsageError("--start expects x_m,y_m,z_m,yaw_deg");
    scene.wMe0 = poseXyzYaw(x, y, z, yaw * M_PI / 180);
  }
  Engine engine;
  ParameterSet& ps = engine.parameters();
  if (opt.has("params")) ps.loadFile(opt.get("params"));
  for (const auto& [key, val] : opt.pairs())
    if (key == "param") setParamOption(ps, val);
  if (opt.has("dof")) {
    const std::string d = opt.get("dof");
    if (d != "4" && d != "6") throw UsageError("--dof must be 4 or 6");
    ps.set("control_dof", d);
  }
  if (opt.has("lambda")) ps.set("lambda_per_s", opt.getDouble("lambda", 0.3));
  if (opt.has("interaction")) ps.set("interaction_matrix", opt.get("interaction"));
  const long frames = opt.getInt("frames", 1500);
  const long max_stopped = opt.getInt("max-stopped", 50);
  if (frames <= 0) throw UsageError("--frames must be > 0");
  if (opt.has("calib")) {
    auto lm = loadLandmark(opt.get("calib"));
    if (!lm) throw InputError(opt.get("calib"), "has no \"landmark\" section (run grasp-cli landmark first)");
    engine.setLandmark(lm);
  }
  engine.setSource(std::make_unique<SimulatedWorld>(scene));

  std::string csv = kHeader;
  std::shared_ptr<const FrameResult> r, last_moving;
  long n = 0, stopped_run = 0, searches = 0;
  while (n < frames && !engine.finished()) {
    r = engine.step();
    if (!r) break;
    ++n;
    searches += r->search_ran ? 1 : 0;
    const ControlOutput& c = r->control;
    stopped_run = c.state == ControlState::Stopped ? stopped_run + 1 : 0;
    if (opt.has("csv")) {
      std::ostringstream row;
      row << fmt(r->time_s);
      for (int k = 0; k < 8; ++k) row << "," << fmt(c.s(k), 9);
      for (int k = 0; k < 8; ++k) row << "," << fmt(c.s_star(k), 9);
      for (int k = 0; k < 6; ++k) row << "," << fmt(c.velocity(k), 9);
      row << "," << fmt(c.error_norm) << "," << fmt(c.pixel_error_px) << "," << toString(c.state) << ","
          << csvQuote(c.state == ControlState::Stopped ? std::string(toString(c.reason)) : "") << ","
          << csvQuote(r->grasp[0].status) << "," << csvQuote(r->grasp[1].status) << ","
          << fmt(r->robot.position_error_m) << "," << fmt(r->robot.yaw_error_deg) << "\n";
      csv += row.str();
    }
    if (stopped_run >= max_stopped) break;
  }
  if (opt.has("csv")) writeOutput(opt.get("csv"), csv);
  if (!r) {
    std::cout << "servo: no frame was produced\n";
    return 0;
  }
  const ControlOutput& c = r->control;
  std::cout << "scene: " << scene_path << " (" << scene.name << "), " << ps.getString("control_dof")
            << " d.o.f., lambda " << ps.getDouble("lambda_per_s") << " 1/s, interaction matrix "
            << ps.getString("interaction_matrix") << "\n";
  if (c.state == ControlState::Converged)
    std::cout << "result: CONVERGED after " << n << " frames (" << fmt(r->time_s, 4) << " s simulated)\n";
  else if (c.state == ControlState::Stopped)
    std::cout << "result: NOT converged: stopped after " << n << " frames (" << toString(c.reason)
              << "): " << c.reason_text << "\n";
  else
    std::cout << "result: NOT converged within " << n << " frames (still moving)\n";
  std::cout << "final pixel error: " << fmt(c.pixel_error_px, 4)
            << " px (max over the 4 image points), feature error " << fmt(c.error_norm, 4) << "\n";
  if (r->robot.desired_known)
    std::cout << "final pose error: " << fmt(r->robot.position_error_m * 1000, 4) << " mm, yaw "
              << fmt(r->robot.yaw_error_deg, 4) << " deg (ground truth)\n";
  else
    std::cout << "final pose error: unknown (no target was computed)\n";
  std::cout << "grasp searches: " << searches << ", target: " << toString(r->target.status)
            << (r->target.message.empty() ? "" : " (" + r->target.message + ")") << "\n";
  if (!c.rank_note.empty()) std::cout << "note: " << c.rank_note << "\n";
  return 0;
}

const Registration reg{
    "servo",
    "SCENE.json [--dof 4|6] [--lambda 0.3] [--frames N] [--csv FILE] [--interaction desired|current|mean]"
    " [--start x,y,z,yaw_deg] [--calib CALIB_WITH_LANDMARK] [--params FILE] [--param NAME=VALUE]",
    "closed-loop visual servoing on a simulated scene; prints a summary, CSV one row per frame", &runServo};

}  // namespace
}  // namespace gw::cli
