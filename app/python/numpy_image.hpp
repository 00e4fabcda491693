#pragma once
// Images between NumPy and OpenCV for the Python module: 8-bit gray (H x W) or BGR
// (H x W x 3) arrays, OpenCV's channel order.
#include <pybind11/numpy.h>

#include <opencv2/core.hpp>

namespace gw::python {

/// A uint8 array of shape (H, W) or (H, W, 3) as a cv::Mat that shares the array's memory
/// when each row's pixels are contiguous (any row stride: slices of rows or columns of an
/// image share too), else a contiguous copy. The array must outlive the Mat.
/// TypeError for another dtype, ValueError for another shape or an empty image.
cv::Mat matFromArray(const pybind11::array& image);

/// A copy of `m` as a NumPy array: CV_8UC1/CV_8UC3 -> uint8 (H, W[, 3]), CV_32FC1 ->
/// float32, CV_64FC1 -> float64. An empty Mat gives an empty (0, 0) uint8 array.
pybind11::array arrayFromMat(const cv::Mat& m);

/// `m` as a NumPy array without a copy: the array keeps a reference to m's buffer (OpenCV's
/// reference count) and shares its memory, any row stride. Only for a Mat nothing else writes
/// to afterwards (an image just read, a result made for the caller). A Mat over memory OpenCV
/// did not allocate (no reference count) is copied as by arrayFromMat. Same dtypes.
pybind11::array arraySharingMat(cv::Mat m);

}  // namespace gw::python
