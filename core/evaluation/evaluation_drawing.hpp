#pragma once
// Overlays of the grasp benchmark (drawing only; the evaluation computes):
// the true mask's outline (blue) when given, every ground-truth rectangle
// (green, thin), the first top_k predictions (orange, thin) and the
// first-ranked prediction (red, thick; scored width = opening / 2), with the
// jaw sides marked.
#include <opencv2/core.hpp>
#include <vector>

#include "evaluation/grasp_evaluation.hpp"

namespace gw {

/// Draws rectangle `r` (width across = `across_px`) on a BGR canvas.
void drawGraspRectangle(cv::Mat& canvas, const GraspRectangle& r, double across_px, const cv::Scalar& colour,
                        int thickness);

/// The overlay of one evaluated view on `image` (gray or colour); `mask` may be empty.
cv::Mat evaluationOverlay(const cv::Mat& image, const ViewEvaluation& row, const cv::Mat1b& mask,
                          const GraspMetricParams& metric = {});

}  // namespace gw
