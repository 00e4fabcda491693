#include "perception/floor_segmentation.hpp"

#include <cstdio>

namespace gw {

FloorSegmentationResult segmentByFloorModel(const cv::Mat& image, const FloorSegmentationParams& p) {
  FloorSegmentationResult r;
  if (image.empty()) return r;
  r.threshold_sigma = p.cut.object_threshold_sigma;
  r.model = fitFloorModel(image, p.model, r.threshold_sigma);
  r.mask = cutObjects(r.model.distance, r.model.lab, p.cut);
  r.bridges = joinNearbyPieces(r.mask, p.pieces);
  r.model.lab.release();  // the features are the cut's: results stay small
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "floor model (%s): %s; graph cut t = %.1f sigma, smoothness %.1f; %d piece(s) joined",
                r.model.colour ? "L*a*b*" : "gray", r.model.message.c_str(), r.threshold_sigma,
                p.cut.smoothness, r.bridges);
  r.message = buf;
  return r;
}

}  // namespace gw
