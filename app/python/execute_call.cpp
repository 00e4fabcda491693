#include "execute_call.hpp"

#include "command.hpp"
#include "execute_run.hpp"
#include "image_calls.hpp"
#include "py_json.hpp"
#include "py_support.hpp"

namespace gw::python {

namespace py = pybind11;

namespace {

cli::ExecuteRequest requestOf(long grasp, const py::object& center, const py::object& angle_deg,
                              const py::object& opening_px, const std::string& gripper, double px_per_mm,
                              bool trace) {
  cli::ExecuteRequest r;
  if (grasp < -1) throw cli::UsageError("--grasp expects an integer >= 0, got " + std::to_string(grasp));
  r.grasp = grasp;
  if (!center.is_none()) {
    const py::sequence c = center.cast<py::sequence>();
    if (c.size() != 2) throw cli::UsageError("--grasp-center expects U,V (two numbers)");
    r.center_px = cv::Point2d(c[0].cast<double>(), c[1].cast<double>());
  }
  if (!angle_deg.is_none()) r.angle_deg = angle_deg.cast<double>();
  if (!opening_px.is_none()) r.opening_px = opening_px.cast<double>();
  r.gripper = gripper;
  r.px_per_mm = px_per_mm;
  r.trace = trace;
  cli::checkExecuteRequest(r);
  return r;
}

}  // namespace

py::dict executeDict(const py::object& input, const py::object& params, long grasp, const py::object& center,
                     const py::object& angle_deg, const py::object& opening_px, const std::string& gripper,
                     double px_per_mm, bool trace) {
  cli::ExecuteRequest request = requestOf(grasp, center, angle_deg, opening_px, gripper, px_per_mm, trace);
  ParameterSet set = cli::executeParameters();
  std::shared_ptr<const PerceptionResult> per;
  std::string file;
  cv::Mat image;
  if (py::isinstance<NativePerception>(input)) {
    const NativePerception& p = input.cast<const NativePerception&>();
    refusePerceptionParams(params, "execute");
    for (const ParamSpec& s : set.specs()) set.set(s.name, p.parameters.value(s.name));
    per = p.result;
  } else {
    image = inputImage(input, file);
  }
  applyParams(set, params);
  nlohmann::json doc;
  runInterruptible([&](const std::atomic<bool>& cancel) {  // Ctrl-C stops the robust samples
    request.cancel = &cancel;
    cli::applyExecuteGripper(request, set);
    if (!per)
      per = std::make_shared<const PerceptionResult>(perceive(image, PerceptionParams::fromParameters(set)));
    doc = cli::executeOnPerception(request, *per, set, file).document;
  });
  return toPython(doc);
}

void bindExecuteCall(py::module_& m) { m.def("execute", &executeDict); }

}  // namespace gw::python
