#include "teaching_model.hpp"

#include <opencv2/imgproc.hpp>

#include "session.hpp"

namespace gw::app {

TeachingModel::TeachingModel(Session* session) : QObject(session), session_(session) {
  connect(session->playback(), &PlaybackController::frameChanged, this, &TeachingModel::onFrame);
}

QString TeachingModel::objectSource() const {
  if (usesPolygon()) return tr("drawn polygon (%1 vertices)").arg(polygon_.size());
  if (!object_) return tr("no object");
  return tr("frame %1, left image, selected object").arg(frame_ ? frame_->frame_index : -1);
}

bool TeachingModel::pointsValid() const {
  if (!object_) return false;
  for (const LocationCoord& l : {p1_, p2_})
    if (l.contour < 0 || static_cast<std::size_t>(l.contour) >= object_->contours.size() || l.point < 0 ||
        static_cast<std::size_t>(l.point) >=
            object_->contours[static_cast<std::size_t>(l.contour)].points.size())
      return false;
  return true;
}

void TeachingModel::setPoints(LocationCoord p1, LocationCoord p2) {
  if (p1 == p1_ && p2 == p2_) return;
  p1_ = p1;
  p2_ = p2;
  emit pointsChanged();
}

void TeachingModel::setPoint(int which, LocationCoord p) {
  setPoints(which == 0 ? p : p1_, which == 0 ? p2_ : p);
}

void TeachingModel::defaultPoints(const GraspSearchResult* search) {
  if (pointsValid()) return;
  if (search && search->selectedGrasp()) {
    p1_ = search->selectedGrasp()->p1_loc;
    p2_ = search->selectedGrasp()->p2_loc;
  } else if (object_ && !object_->empty()) {
    const int n = static_cast<int>(object_->external().points.size());
    p1_ = {0, 0};
    p2_ = {0, n / 2};
  }
}

void TeachingModel::onFrame(const FramePtr& f) {
  frame_ = f;
  if (usesPolygon()) return;
  const ObjectDescription* o = f ? f->left_perception.selectedObject() : nullptr;
  object_ = o ? std::shared_ptr<const ObjectDescription>(f, o) : nullptr;
  image_ = f ? f->left_gray : cv::Mat();
  ++revision_;
  defaultPoints(f && o ? &f->left_search : nullptr);
  emit objectChanged();
  emit pointsChanged();
}

void TeachingModel::rebuildFromPolygon() {
  cv::Size size(640, 480);
  if (frame_ && !frame_->left_gray.empty()) size = frame_->left_gray.size();
  cv::Mat1b img(size, uchar(30));
  std::vector<cv::Point> pts;
  for (const cv::Point2d& p : polygon_) pts.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(220), cv::LINE_8);
  PerceptionParams pp;
  try {
    pp = PerceptionParams::fromParameters(session_->parameters());
  } catch (const std::exception&) {
  }
  const PerceptionResult per = perceive(img, pp);
  const ObjectDescription* o = per.selectedObject();
  polygon_object_ = o ? std::make_shared<ObjectDescription>(*o) : nullptr;
  object_ = polygon_object_;
  image_ = img;
}

bool TeachingModel::setPolygon(const std::vector<cv::Point2d>& polygon_px) {
  if (polygon_px.size() < 3) return false;
  const auto old = polygon_;
  polygon_ = polygon_px;
  rebuildFromPolygon();
  if (!object_) {
    session_->log(LogLevel::Warning, tr("the drawn polygon gives no object (too small?)"));
    polygon_ = old;
    if (old.empty())
      onFrame(frame_);
    else
      rebuildFromPolygon();
    return false;
  }
  ++revision_;
  p1_ = p2_ = {-1, -1};
  defaultPoints(nullptr);
  emit objectChanged();
  emit pointsChanged();
  return true;
}

void TeachingModel::clearPolygon() {
  if (polygon_.empty()) return;
  polygon_.clear();
  polygon_object_.reset();
  p1_ = p2_ = {-1, -1};
  onFrame(frame_);
}

nlohmann::json TeachingModel::saveState() const {
  nlohmann::json poly = nlohmann::json::array();
  for (const auto& p : polygon_) poly.push_back({p.x, p.y});
  return {{"p1", {p1_.contour, p1_.point}}, {"p2", {p2_.contour, p2_.point}}, {"polygon", poly}};
}

void TeachingModel::restoreState(const nlohmann::json& j) {
  if (!j.is_object()) return;
  try {
    std::vector<cv::Point2d> poly;
    if (j.contains("polygon") && j["polygon"].is_array())
      for (const auto& v : j["polygon"]) poly.emplace_back(v.at(0).get<double>(), v.at(1).get<double>());
    if (poly.size() >= 3)
      setPolygon(poly);
    else
      clearPolygon();
    auto loc = [&](const char* k) {
      const auto& a = j.at(k);
      return LocationCoord{a.at(0).get<int>(), a.at(1).get<int>()};
    };
    if (j.contains("p1") && j.contains("p2")) setPoints(loc("p1"), loc("p2"));
  } catch (const nlohmann::json::exception& e) {
    session_->log(LogLevel::Warning, tr("teaching state ignored: %1").arg(e.what()));
  }
}

}  // namespace gw::app
