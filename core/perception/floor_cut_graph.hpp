#pragma once
// The graph of the floor model's cut (floor_cut.hpp) over a part of an image: the pixels whose
// label is free get a vertex, a data term and GrabCut's contrast-sensitive Potts edges
//   w_pq = scale gamma / |p - q| exp(-beta |I_p - I_q|^2)         (8 neighbours)
// to their free neighbours; a free pixel next to a pixel of fixed label pays w_pq in its data
// term for the other label (the fixed pixel's edge is cut then). Solved exactly by max-flow
// (Boykov and Kolmogorov, OpenCV's GCGraph). Shared by the one-level cut and the
// coarse-to-fine cut (floor_cut_coarse.hpp).
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

/// The pixel labels of a cut: kLabelFloor and kLabelObject fixed, kLabelFree to be solved.
constexpr unsigned char kLabelFloor = 0, kLabelFree = 128, kLabelObject = 255;

/// The graph's regions: bounding boxes (plus margin, clipped) of the pixels with
/// candidate != 0, merged while two overlap, sorted top to bottom.
std::vector<cv::Rect> graphRegions(const cv::Mat1b& candidate, int margin);

/// beta = 1 / (2 <|I_p - I_q|^2>) over the neighbour pairs (right, down-left, down, down-right)
/// of the rows v = 0, row_step, 2 row_step, ... (row_step 1: all; a larger step estimates the
/// same mean from a sample of rows).
double contrastBeta(const cv::Mat3f& lab, int row_step = 1);

/// Data terms per pixel, one of two forms: the floor model's, from its distance D (sigmas) and
/// t: U(floor) = min(D, 3 t)^2 / 2, U(object) = t^2 / 2 (floor_cut.hpp); or given per pixel
/// (`floor_cost`, `object_cost`: sums over a block of the coarse level, floor_cut_coarse.hpp).
struct CutCosts {
  const cv::Mat1f* distance = nullptr;     ///< D, when the floor model's form
  double threshold_sigma = 0;              ///< t
  const cv::Mat1f* floor_cost = nullptr;   ///< U(floor), when given
  const cv::Mat1f* object_cost = nullptr;  ///< U(object), when given
};

/// Solves the free pixels of `labels` (in: kLabelFloor / kLabelObject / kLabelFree; out: 0 / 255)
/// for the data terms `costs` (same size), the features `lab`, beta and the edge weight
/// `gamma_scaled` (gamma times the length of one pixel's side in the cut's unit).
void solveFreeLabels(const CutCosts& costs, const cv::Mat3f& lab, double beta, double gamma_scaled,
                     cv::Mat1b labels);

}  // namespace gw
