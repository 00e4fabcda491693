#pragma once
// Grasp predictors scored by the benchmark (grasp_evaluation.hpp): from an
// image (RGB through the perception filter, or a true 0/255 mask) to a ranked
// list of gripper rectangles.
//  - Workbench: perception (thesis 4.2) + grasp search (algorithm 5.1) with the
//    given parameters; every squeezing grasp of the search, in the search's
//    order (stable first, then by global quality), as graspRectangle() of its
//    contacts with the GraspParams' clearance, finger width and opening range;
//    with quality_preset = mechanics, reordered by rankByRobustSuccess first.
//  - Naive (the reference rule of the Jacquard dev README): one rectangle
//    through the centroid of the selected object, closing across its minor
//    inertia axis (angle = theta_min + 90 deg), opening = the object's extent
//    along that direction (external contour projected on it), jaw = finger width.
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp.hpp"
#include "grasp/grasp_rectangle.hpp"
#include "perception/object_mask.hpp"
#include "perception/perception.hpp"

namespace gw {

enum class GraspPredictor { Workbench, Naive };
inline constexpr auto kGraspPredictorTable = makeEnumTable<GraspPredictor>(
    "predictor", {{GraspPredictor::Workbench, "workbench"}, {GraspPredictor::Naive, "naive"}});
constexpr const auto& enumTable(GraspPredictor) { return kGraspPredictorTable; }

enum class PredictorInput { Rgb, Mask };
inline constexpr auto kPredictorInputTable =
    makeEnumTable<PredictorInput>("input", {{PredictorInput::Rgb, "rgb"}, {PredictorInput::Mask, "mask"}});
constexpr const auto& enumTable(PredictorInput) { return kPredictorInputTable; }

struct PredictorOptions {
  GraspPredictor predictor = GraspPredictor::Workbench;
  PredictorInput input = PredictorInput::Rgb;
  PerceptionParams perception;  ///< for Mask input the binarization is replaced by "mask > 127"
  GraspParams grasp;
  ExecutionParams execution;    ///< the mechanics preset's simulator (robust_ranking.hpp)
  RobustRankingParams ranking;  ///< its K and samples
};

struct GraspPrediction {
  std::vector<GraspRectangle> ranked;  ///< best first; empty when nothing was found
  cv::Mat1b mask;                      ///< the object mask used (selected object only), 255 = object
  std::string status;                  ///< "ok" or why nothing was predicted
  std::string message;                 ///< perception and search messages
  PerceptionResult perception;
};

/// Runs the predictor on `image` (colour/gray image for Rgb, 0/255 mask for Mask).
GraspPrediction predictGrasps(const cv::Mat& image, const PredictorOptions& options);

/// The naive rule on one object (see above).
GraspRectangle naiveGrasp(const ObjectDescription& object, double finger_width_px);

}  // namespace gw
