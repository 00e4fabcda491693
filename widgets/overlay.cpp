#include "widgets/overlay.hpp"

namespace gw::widgets {

const std::vector<LayerInfo>& standardLayers() {
  static const std::vector<LayerInfo> layers = {
      {"floor", "Floor model: the floor's colour with its illumination gradient", false},
      {"distance", "Floor model: distance from floor or shadow (D / t)", false},
      {"shadow", "Shadow model: shadow on the floor", false},
      {"object", "Graph cut: object labels (not floor, not shadow)", false},
      {"mask", "Binarized mask", false},
      {"walls", "Object walls: top face, base points", true},
      {"contours_external", "Contours (external)", true},
      {"contours_internal", "Contours (internal / holes)", true},
      {"samples", "m-sampled points", false},
      {"polygon", "Polygonal approximation (vertices, edges)", true},
      {"spline_curve", "B-spline curve", true},
      {"spline_control", "B-spline control polygon and points", true},
      {"spline_breaks", "B-spline break locations (last refinement)", true},
      {"regions", "Grasp regions", true},
      {"pairs", "Compatible region pairs", false},
      {"candidates", "All candidate grasps", false},
      {"selected", "Selected grasp (normals, friction cones)", true},
      {"centroid", "Centroid and inertia axes", true},
      {"tracking_window", "Tracking window (alg. 5.2)", false},
      {"landmark", "Landmark segment", true},
      {"target_box", "Target bounding box (and current box)", true},
      {"fingers", "Finger tips", true},
      {"target_grasp", "Target grasp points p1*, p2*", true},
      {"trajectory", "Grasp-point trajectories", true},
      {"ground_truth", "Ground-truth grasps (benchmark view)", true},
  };
  return layers;
}

const std::vector<LegacyLayerId>& legacyLayerIds() {
  // Session files of earlier builds: "target" and "tracking" were placeholders; "background" was
  // the border model's surface, now the floor model's.
  static const std::vector<LegacyLayerId> ids = {{"target", "target_grasp"},
                                                 {"target", "target_box"},
                                                 {"tracking", "tracking_window"},
                                                 {"background", "floor"}};
  return ids;
}

}  // namespace gw::widgets
