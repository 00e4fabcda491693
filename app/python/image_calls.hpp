#pragma once
// The Python module's image functions (perception, grasp search, quality map), on the code
// paths of `grasp-cli search` and `grasp-cli qualitymap`, returning the CLI's JSON documents
// as dicts with a few NumPy extras.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "common/image_file.hpp"
#include "common/parameters.hpp"
#include "perception/perception.hpp"

namespace gw::python {

/// A perception result kept for search(): the input image (a copy), the parameter set it
/// was perceived with, and the result. Pickled as (image, parameters): unpickling perceives
/// the image again (deterministic, so the same result).
struct NativePerception {
  cv::Mat image;
  ParameterSet parameters;
  std::shared_ptr<const PerceptionResult> result;
};

/// The image of `input` (a copy: it outlives the call): an ndarray, or a str path read as
/// grasp-cli reads it (then `file` is set). Gray8: as grasp-cli qualitymap reads it (BT.601
/// luma of a colour image). TypeError for anything else.
cv::Mat inputImage(const pybind11::object& input, std::string& file,
                   ImageReadMode mode = ImageReadMode::Unchanged);

/// ValueError when `params` names a perception parameter: `function` (search, execute) of a
/// Perception keeps the perception it was given.
void refusePerceptionParams(const pybind11::object& params, const std::string& function);

/// Perceives `image` (ndarray, or str: a file read as grasp-cli reads it) with the
/// perception + grasp-search parameter set updated by `params`.
NativePerception perceiveImage(const pybind11::object& image, const pybind11::object& params);

/// The perception part of the search document (image, threshold, segmentation, objects,
/// selected_object, perception_status, status "ok" | "no_object", message), plus "mask"
/// (uint8 H x W, 255 = object class) and "contours_px" (the selected object's contours,
/// float64 N x 2 arrays of [u, v]).
pybind11::dict perceptionDict(const NativePerception& p);

/// grasp-cli search's document (with "file" when `input` is a path, "parameters",
/// "time_us") plus "curvature_deg" (per contour of the selected object, float64 arrays
/// index-aligned with "contours_px") and "contours_px". `input`: ndarray, path or
/// NativePerception (whose perception parameters are kept: `params` may only change the
/// grasp-search ones; a perception parameter in it is a ValueError).
pybind11::dict searchDict(const pybind11::object& input, const pybind11::object& params);

/// grasp-cli qualitymap's document for an image (ndarray or path) plus "quality" (float32
/// samples x samples, NaN on the diagonal) and "map_image" (BGR uint8, cell_px per sample).
pybind11::dict qualityMapDict(const pybind11::object& input, const pybind11::object& params, int max_samples,
                              int cell_px);

/// Registers NativePerception (with its pickling) and the functions above in `m`.
void bindImageCalls(pybind11::module_& m);

}  // namespace gw::python
