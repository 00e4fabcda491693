#pragma once
// Teaching mode's document part (owned by the Session): the object being taught
// on and the two grasp points placed on it. The object is the selected object
// of the shown frame's left image (simulated scene or image file), or a
// polygon drawn with the mouse (rasterised and perceived like any image, so its
// contours come from the same perception, thesis 4.2). Docks listen to
// objectChanged() / pointsChanged() and call the setters; they never talk to
// each other. The points and the drawn polygon are saved in session files
// (panel state "teaching").
#include <QObject>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "engine_worker.hpp"
#include "perception/object_description.hpp"

namespace gw::app {

class Session;

class TeachingModel : public QObject {
  Q_OBJECT
 public:
  explicit TeachingModel(Session* session);

  /// The object, nullptr when the frame has none (and no polygon is drawn).
  std::shared_ptr<const ObjectDescription> object() const { return object_; }
  /// The gray image the object was found in (the frame's left image or the polygon's raster).
  const cv::Mat& image() const { return image_; }
  QString objectSource() const;
  bool usesPolygon() const { return !polygon_.empty(); }
  const std::vector<cv::Point2d>& polygon() const { return polygon_; }
  /// A change counter of the object (a new frame or polygon).
  int objectRevision() const { return revision_; }

  LocationCoord point(int which) const { return which == 0 ? p1_ : p2_; }
  bool pointsValid() const;

  void setPoints(LocationCoord p1, LocationCoord p2);
  void setPoint(int which, LocationCoord p);
  /// Teaches on a polygon (image px, >= 3 vertices) instead of the frame's object;
  /// returns false (and logs) when it gives no object.
  bool setPolygon(const std::vector<cv::Point2d>& polygon_px);
  /// Back to the frame's object.
  void clearPolygon();

  nlohmann::json saveState() const;
  void restoreState(const nlohmann::json& j);

 signals:
  void objectChanged();
  void pointsChanged();

 private:
  void onFrame(const FramePtr& f);
  void rebuildFromPolygon();
  void defaultPoints(const GraspSearchResult* search);
  Session* session_;
  FramePtr frame_;
  std::shared_ptr<const ObjectDescription> object_;
  std::shared_ptr<ObjectDescription> polygon_object_;
  cv::Mat image_;
  std::vector<cv::Point2d> polygon_;
  LocationCoord p1_{-1, -1}, p2_{-1, -1};
  int revision_ = 0;
};

}  // namespace gw::app
