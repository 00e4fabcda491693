#include "run_calls.hpp"

#include "command.hpp"
#include "common/enum_table.hpp"
#include "execute_run.hpp"
#include "options.hpp"
#include "pipeline/engine.hpp"
#include "pipeline/frame_csv.hpp"
#include "py_json.hpp"
#include "py_support.hpp"
#include "simulation/simulated_world.hpp"
#include "track_run.hpp"

namespace gw::python {

namespace py = pybind11;

py::list trackRows(const std::string& spec, const std::string& method, const py::object& params, long frames,
                   bool stereo) {
  ParameterSet set = cli::trackParameters();
  applyParams(set, params);
  cli::applyTrackMethod(set, method);
  if (frames == 0 || frames < -1) throw cli::UsageError("--frames expects an integer >= 1");
  nlohmann::json rows;
  runInterruptible([&](const std::atomic<bool>& cancel) {
    rows = cli::trackSequence(spec, set, frames, stereo, [&](const cli::TrackedFrame&) { return !cancel; });
  });
  return toPython(rows);
}

py::dict servoRun(const std::string& scene_path, const std::string& dof, long frames, long seed,
                  const py::object& params) {
  Scene scene = loadScene(scene_path);
  auto engine = std::make_unique<Engine>();
  ParameterSet& ps = engine->parameters();
  applyParams(ps, params);
  if (!dof.empty()) {
    if (dof != "4" && dof != "6") throw cli::UsageError("--dof must be 4 or 6");
    ps.set("control_dof", dof);
  }
  if (frames <= 0) throw cli::UsageError("--frames must be > 0");
  if (seed > 2147483647) throw cli::UsageError("seed must be in [0, 2147483647]");
  if (seed >= 0) scene.render.seed = static_cast<std::uint64_t>(seed);
  const std::string scene_name = scene.name;
  engine->setSource(std::make_unique<SimulatedWorld>(std::move(scene)));
  FrameCsv csv;
  std::shared_ptr<const FrameResult> r;
  long n = 0, searches = 0;
  runInterruptible([&](const std::atomic<bool>& cancel) {
    long stopped_run = 0;
    while (n < frames && !engine->finished() && !cancel) {
      auto next = engine->step();
      if (!next) break;
      r = next;
      ++n;
      searches += r->search_ran ? 1 : 0;
      stopped_run = r->control.state == ControlState::Stopped ? stopped_run + 1 : 0;
      csv.add(*r);
      if (stopped_run >= 50) break;
    }
  });
  nlohmann::json j = {{"scene", scene_path},
                      {"scene_name", scene_name},
                      {"dof", ps.getString("control_dof")},
                      {"lambda_per_s", ps.getDouble("lambda_per_s")},
                      {"frames", n},
                      {"grasp_searches", searches},
                      {"csv", csv.text()}};
  const ControlOutput c = r ? r->control : ControlOutput{};
  j["state"] = toString(c.state);
  j["converged"] = r && c.state == ControlState::Converged;
  j["reason"] =
      c.state == ControlState::Stopped ? nlohmann::json(toString(c.reason)) : nlohmann::json(nullptr);
  j["reason_text"] = c.reason_text;
  j["pixel_error_px"] = c.pixel_error_px;
  j["error_norm"] = c.error_norm;
  const bool truth = r && r->robot.desired_known;
  j["position_error_m"] = truth ? nlohmann::json(r->robot.position_error_m) : nlohmann::json(nullptr);
  j["yaw_error_deg"] = truth ? nlohmann::json(r->robot.yaw_error_deg) : nlohmann::json(nullptr);
  return toPython(j);
}

py::dict defaultParameters(const std::string& kind) {
  if (kind == "search") return paramsDict(cli::rankingParameters());
  if (kind == "track") return paramsDict(cli::trackParameters());
  if (kind == "servo") return paramsDict(Engine().parameters());
  if (kind == "execute") return paramsDict(cli::executeParameters());
  throw py::value_error("kind must be search, track, servo or execute, not '" + kind + "'");
}

void bindRunCalls(py::module_& m) {
  m.def("track", &trackRows);
  m.def("servo", &servoRun);
  m.def("parameters", &defaultParameters);
  m.def("frame_csv_header", [] { return FrameCsv::header(); });
}

}  // namespace gw::python
