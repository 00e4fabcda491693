#include "evaluation/grasp_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {

GraspRectangle naiveGrasp(const ObjectDescription& object, double finger_width_px) {
  const ShapeMoments& m = object.moments;
  const double a = m.theta_min_rad + CV_PI / 2;
  const cv::Point2d dir(std::cos(a), std::sin(a));
  double lo = 1e300, hi = -1e300;
  for (const cv::Point2d& p : object.external().points) {
    const double s = (p - m.centroid_px).dot(dir);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  GraspRectangle r;
  r.center_px = m.centroid_px;
  r.angle_deg = a * 180.0 / CV_PI;
  r.opening_px = hi > lo ? hi - lo : 0.0;
  r.jaw_px = finger_width_px;
  return r;
}

namespace {

/// The selected object's pixels of the binarization mask (other objects removed).
cv::Mat1b selectedMask(const PerceptionResult& per) {
  const ObjectDescription* o = per.selectedObject();
  if (!o) return cv::Mat1b::zeros(per.image_size);
  std::vector<std::vector<cv::Point>> outer(1);
  for (const cv::Point2d& p : o->external().points) outer[0].emplace_back(cvRound(p.x), cvRound(p.y));
  cv::Mat1b region = cv::Mat1b::zeros(per.image_size);
  cv::fillPoly(region, outer, cv::Scalar(255));
  cv::dilate(region, region, cv::Mat(), cv::Point(-1, -1), 2);  // the smoothed contour cuts corners
  cv::Mat1b out;
  cv::bitwise_and(per.binarization.mask, region, out);
  return out;
}

}  // namespace

GraspPrediction predictGrasps(const cv::Mat& image, const PredictorOptions& opt) {
  GraspPrediction out;
  PerceptionParams pp = opt.perception;
  if (opt.input == PredictorInput::Mask) {
    pp.binarization.threshold_method = ThresholdMethod::Manual;
    pp.binarization.manual_threshold = 127;
    pp.binarization.polarity = ObjectPolarity::BrightObject;
    pp.segmentation.method = SegmentationMethod::Threshold;
  }
  out.perception = perceive(image, pp);
  out.message = out.perception.message;
  const ObjectDescription* obj = out.perception.selectedObject();
  if (!obj) {
    out.status = toString(out.perception.status);
    return out;
  }
  out.mask = selectedMask(out.perception);
  if (opt.predictor == GraspPredictor::Naive) {
    out.ranked.push_back(naiveGrasp(*obj, opt.grasp.finger_width_px));
    out.status = "ok";
    return out;
  }
  GraspSearchResult res = GraspSearch(opt.grasp).search(*obj);
  rankByRobustSuccess(res, *obj, opt.grasp, opt.execution, opt.ranking);
  out.message += "; " + res.message;
  const GraspParams& g = opt.grasp;
  for (const Grasp& gr : res.grasps)
    if (gr.type == GraspType::Squeezing)
      out.ranked.push_back(graspRectangle(gr.p1_px, gr.p2_px, g.clearance_px, g.finger_width_px,
                                          g.min_opening_px, g.max_opening_px));
  out.status = out.ranked.empty() ? std::string(name(res.status)) : "ok";
  return out;
}

}  // namespace gw
