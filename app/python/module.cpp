// The native part of the Python package grasp_workbench (app/python/grasp_workbench): the
// functions return the CLI's JSON documents as dicts; the package turns them into typed,
// picklable records (grasp_workbench/results.py).
#include <pybind11/pybind11.h>

#include <opencv2/core/utils/logger.hpp>

#include <cstdint>
#include <utility>

#include "common/image_file.hpp"
#include "common/install_layout.hpp"
#include "eval_calls.hpp"
#include "execute_call.hpp"
#include "image_calls.hpp"
#include "numpy_image.hpp"
#include "py_support.hpp"
#include "run_calls.hpp"
#include "sweep_calls.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_native, m) {
  m.doc() = "Grasp Workbench native module (use the package grasp_workbench)";
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  (void)gw::binaryDir();  // pinned now: the module's path may be relative to the working folder
  gw::python::registerErrors(m);
  m.attr("__version__") = gw::versionString();
  m.def(
      "read_image",
      [](const std::string& path, bool gray) {
        cv::Mat image;
        {
          py::gil_scoped_release release;
          image = gw::readImageFile(path, gray ? gw::ImageReadMode::Gray8 : gw::ImageReadMode::Unchanged);
        }
        return gw::python::arraySharingMat(std::move(image));  // a fresh buffer: no copy
      },
      py::arg("path"), py::arg("gray") = false);
  m.def("data_dir", [] { return gw::dataDir(); });
  // For the tests of the zero-copy input: where the cv::Mat made from `image` has its pixels.
  m.def("_mat_data_address", [](const py::array& image) {
    return reinterpret_cast<std::uintptr_t>(gw::python::matFromArray(image).data);
  });
  gw::python::bindImageCalls(m);
  gw::python::bindRunCalls(m);
  gw::python::bindEvalCalls(m);
  gw::python::bindSweepCalls(m);
  gw::python::bindExecuteCall(m);
}
