#include "numpy_image.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace gw::python {

namespace py = pybind11;

cv::Mat matFromArray(const py::array& image) {
  const py::dtype dt = image.dtype();
  if (dt.kind() != 'u' || dt.itemsize() != 1)
    throw py::type_error("image must be a uint8 array (8-bit gray or BGR), got dtype " +
                         dt.attr("name").cast<std::string>());
  const py::ssize_t nd = image.ndim();
  if (nd != 2 && !(nd == 3 && image.shape(2) == 3)) {
    std::string shape;
    for (py::ssize_t i = 0; i < nd; ++i) shape += (i ? ", " : "") + std::to_string(image.shape(i));
    throw py::value_error("image must have shape (H, W) or (H, W, 3), got (" + shape + ")");
  }
  const int rows = static_cast<int>(image.shape(0)), cols = static_cast<int>(image.shape(1));
  if (rows <= 0 || cols <= 0) throw py::value_error("image is empty");
  const int channels = nd == 3 ? 3 : 1;
  const bool pixels_contiguous = (nd == 2 || image.strides(2) == 1) && image.strides(1) == channels;
  const py::ssize_t row_stride = image.strides(0);
  if (pixels_contiguous && row_stride >= cols * channels)
    return cv::Mat(rows, cols, CV_8UC(channels), const_cast<void*>(image.data()),
                   static_cast<std::size_t>(row_stride));
  const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> dense(image);
  return cv::Mat(rows, cols, CV_8UC(channels), const_cast<std::uint8_t*>(dense.data())).clone();
}

py::array arrayFromMat(const cv::Mat& m) {
  if (m.empty()) return py::array_t<std::uint8_t>(std::vector<py::ssize_t>{0, 0});
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  std::vector<py::ssize_t> shape{c.rows, c.cols};
  if (c.channels() > 1) shape.push_back(c.channels());
  switch (c.depth()) {
    case CV_8U: {
      py::array_t<std::uint8_t> a(shape);
      std::memcpy(a.mutable_data(), c.data, c.total() * c.elemSize());
      return a;
    }
    case CV_32F: {
      py::array_t<float> a(shape);
      std::memcpy(a.mutable_data(), c.data, c.total() * c.elemSize());
      return a;
    }
    case CV_64F: {
      py::array_t<double> a(shape);
      std::memcpy(a.mutable_data(), c.data, c.total() * c.elemSize());
      return a;
    }
    default:
      throw py::type_error("no NumPy form for an OpenCV image of depth " + std::to_string(c.depth()));
  }
}

py::array arraySharingMat(cv::Mat m) {
  if (m.empty() || m.u == nullptr) return arrayFromMat(m);
  py::dtype dt;
  switch (m.depth()) {
    case CV_8U:
      dt = py::dtype::of<std::uint8_t>();
      break;
    case CV_32F:
      dt = py::dtype::of<float>();
      break;
    case CV_64F:
      dt = py::dtype::of<double>();
      break;
    default:
      return arrayFromMat(m);  // its TypeError
  }
  std::vector<py::ssize_t> shape{m.rows, m.cols};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(m.step[0]),
                                   static_cast<py::ssize_t>(m.elemSize())};
  if (m.channels() > 1) {
    shape.push_back(m.channels());
    strides.push_back(static_cast<py::ssize_t>(m.elemSize1()));
  }
  auto* owner = new cv::Mat(std::move(m));
  const py::capsule keep(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array(dt, shape, strides, owner->data, keep);
}

}  // namespace gw::python
