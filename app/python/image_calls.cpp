#include "image_calls.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/image_file.hpp"
#include "evaluation/image_search.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp/quality_map.hpp"
#include "grasp/quality_map_drawing.hpp"
#include "grasp_json.hpp"
#include "numpy_image.hpp"
#include "options.hpp"
#include "py_json.hpp"
#include "py_support.hpp"
#include "result_json.hpp"

namespace gw::python {

namespace py = pybind11;

namespace {

py::list contourArrays(const PerceptionResult& per) {
  py::list out;
  if (const ObjectDescription* o = per.selectedObject())
    for (const Contour& c : o->contours)
      out.append(arrayFromMat(
          cv::Mat(static_cast<int>(c.points.size()), 2, CV_64F, const_cast<cv::Point2d*>(c.points.data()))));
  return out;
}

NativePerception perceiveMat(cv::Mat image, ParameterSet set) {
  NativePerception p{std::move(image), std::move(set), nullptr};
  const PerceptionParams pp = PerceptionParams::fromParameters(p.parameters);
  py::gil_scoped_release release;
  p.result = std::make_shared<const PerceptionResult>(perceive(p.image, pp));
  return p;
}

}  // namespace

void refusePerceptionParams(const py::object& params, const std::string& function) {
  if (params.is_none() || !py::isinstance<py::dict>(params)) return;
  for (const ParamSpec& s : PerceptionParams::specs())
    if (params.cast<py::dict>().contains(s.name))
      throw cli::UsageError("parameter " + s.name +
                            " is a perception parameter: pass it to perceive(), not to " + function +
                            "() of a Perception");
}

cv::Mat inputImage(const py::object& input, std::string& file, ImageReadMode mode) {
  if (py::isinstance<py::str>(input)) {
    file = input.cast<std::string>();
    py::gil_scoped_release release;
    return readImageFile(file, mode);
  }
  if (!py::isinstance<py::array>(input))
    throw py::type_error("expected an image (uint8 ndarray) or an image file path");
  const cv::Mat m = matFromArray(input.cast<py::array>());
  if (mode == ImageReadMode::Gray8 && m.channels() == 3) {
    cv::Mat gray;
    cv::cvtColor(m, gray, cv::COLOR_BGR2GRAY);
    return gray;
  }
  return m.clone();
}

NativePerception perceiveImage(const py::object& image, const py::object& params) {
  ParameterSet set = cli::rankingParameters();  // as grasp-cli search: the mechanics preset's too
  applyParams(set, params);
  std::string file;
  cv::Mat mat = inputImage(image, file);
  return perceiveMat(std::move(mat), std::move(set));
}

py::dict perceptionDict(const NativePerception& p) {
  const PerceptionResult& per = *p.result;
  nlohmann::json j = cli::searchJson(per, GraspSearchResult{}, GraspParams::fromParameters(p.parameters));
  for (const char* k : {"regions", "pairs", "grasps", "grasps_total", "selected", "grasp_status"}) j.erase(k);
  j["status"] = per.selectedObject() ? "ok" : "no_object";
  j["message"] = per.message;
  py::dict d = toPython(j);
  d["mask"] = arrayFromMat(per.binarization.mask);
  d["contours_px"] = contourArrays(per);
  return d;
}

py::dict searchDict(const py::object& input, const py::object& params) {
  NativePerception p;
  std::string file;
  if (py::isinstance<NativePerception>(input)) {
    p = input.cast<NativePerception>();
    refusePerceptionParams(params, "search");
    applyParams(p.parameters, params);
  } else {
    ParameterSet set = cli::rankingParameters();
    applyParams(set, params);
    cv::Mat image = inputImage(input, file);
    p = perceiveMat(std::move(image), std::move(set));
  }
  const ImageSearchSettings settings = ImageSearchSettings::fromParameters(p.parameters);
  const GraspParams& gp = settings.grasp;
  const PerceptionResult& per = *p.result;
  GraspSearchResult search;
  double time_us = 0;
  {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    search = searchPerceived(p.image, per, settings);  // as grasp-cli search
    time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  nlohmann::json j = cli::searchJson(per, search, gp);
  j["file"] = file.empty() ? nlohmann::json(nullptr) : nlohmann::json(file);
  j["parameters"] = p.parameters.toJson();
  j["time_us"] = time_us;
  py::dict d = toPython(j);
  py::list curvature;
  for (const auto& c : search.curvature_deg)
    curvature.append(
        arrayFromMat(cv::Mat(1, static_cast<int>(c.size()), CV_64F, const_cast<double*>(c.data())))
            .attr("reshape")(-1));
  d["curvature_deg"] = curvature;
  d["contours_px"] = contourArrays(per);
  return d;
}

py::dict qualityMapDict(const py::object& input, const py::object& params, int max_samples, int cell_px) {
  if (max_samples < 2 || max_samples > 4000)
    throw cli::UsageError("--max-samples expects 2..4000, got " + std::to_string(max_samples));
  if (cell_px < 1 || cell_px > 16)
    throw cli::UsageError("--cell expects 1..16, got " + std::to_string(cell_px));
  ParameterSet set = cli::perceptionGraspParameters();
  applyParams(set, params);
  std::string file;
  const cv::Mat image = inputImage(input, file, ImageReadMode::Gray8);
  const GraspParams gp = GraspParams::fromParameters(set);
  const PerceptionParams pp = PerceptionParams::fromParameters(set);
  nlohmann::json j;
  cv::Mat quality, picture;
  {
    py::gil_scoped_release release;
    const PerceptionResult per = perceive(image, pp);
    const ObjectDescription* obj = per.selectedObject();
    if (!obj)
      throw InputError(file.empty() ? "<image>" : file,
                       "no object found" + (per.message.empty() ? "" : ": " + per.message));
    QualityMapOptions mo;
    mo.max_samples = max_samples;
    const QualityMap m = computeQualityMap(*obj, gp, mo);
    j = cli::qualityMapJson(m, *obj, gp);
    quality = m.quality.clone();
    picture = renderQualityMap(m, cell_px);
  }
  j["file"] = file.empty() ? nlohmann::json(nullptr) : nlohmann::json(file);
  py::dict d = toPython(j);
  d["quality"] = arraySharingMat(std::move(quality));  // made for this call: no copy
  d["map_image"] = arraySharingMat(std::move(picture));
  return d;
}

void bindImageCalls(py::module_& m) {
  py::class_<NativePerception>(m, "NativePerception")
      .def(py::pickle(
          [](const NativePerception& p) {
            return py::make_tuple(arrayFromMat(p.image), p.parameters.toJson().dump());
          },
          [](const py::tuple& t) {
            ParameterSet set = cli::rankingParameters();
            set.fromJson(nlohmann::json::parse(t[1].cast<std::string>()));
            return perceiveMat(matFromArray(t[0].cast<py::array>()).clone(), std::move(set));
          }));
  m.def("perceive", [](const py::object& image, const py::object& params) {
    NativePerception p = perceiveImage(image, params);
    py::dict d = perceptionDict(p);
    return py::make_tuple(d, p);
  });
  m.def("search", &searchDict);
  m.def("quality_map", &qualityMapDict);
}

}  // namespace gw::python
