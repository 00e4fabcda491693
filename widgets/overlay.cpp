#include "widgets/overlay.hpp"

namespace gw::widgets {

const std::vector<LayerInfo>& standardLayers() {
  static const std::vector<LayerInfo> layers = {
      {"mask", "Binarized mask", false},
      {"contours_external", "Contours (external)", true},
      {"contours_internal", "Contours (internal / holes)", true},
      {"samples", "m-sampled points", false},
      {"regions", "Grasp regions", true},
      {"pairs", "Compatible region pairs", false},
      {"candidates", "All candidate grasps", false},
      {"selected", "Selected grasp (normals, friction cones)", true},
      {"centroid", "Centroid and inertia axes", true},
      {"tracking", "Tracking window", true},
      {"landmark", "Landmark segment", true},
      {"target", "Target grasp points and bounding box", true},
      {"fingers", "Finger tips", true},
      {"trajectory", "Grasp-point trajectories", true},
  };
  return layers;
}

}  // namespace gw::widgets
