#include "pipeline/grasp_following.hpp"

#include <cmath>

namespace gw {

namespace {
/// Both solutions of the moments translation: as given and with the axis flipped
/// (point reflection through the centroid).
std::pair<std::pair<cv::Point2d, cv::Point2d>, std::pair<cv::Point2d, cv::Point2d>> solutions(
    const ShapeMoments& m, const RelativeGraspCoords& rel) {
  const auto a = graspLineFromRelative(m, rel);
  const cv::Point2d c = m.centroid_px;
  return {a, {2 * c - a.first, 2 * c - a.second}};
}

bool finitePt(const cv::Point2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
}  // namespace

FollowStatus followStatus(TrackingStatus s) {
  switch (s) {
    case TrackingStatus::NewGrasp:
      return FollowStatus::NewGrasp;
    case TrackingStatus::Tracked:
      return FollowStatus::Tracked;
    case TrackingStatus::FromWindow:
      return FollowStatus::FromWindow;
    case TrackingStatus::Unstable:
      return FollowStatus::Unstable;
    case TrackingStatus::Lost:
      return FollowStatus::Lost;
  }
  return FollowStatus::Lost;
}

TrackedGrasp GraspFollower::update(const PerceptionResult& left, const GraspParams& params,
                                   GraspSearchResult* search_out, bool* search_ran) {
  TrackedGrasp t;
  *search_ran = false;
  const ObjectDescription* obj = left.selectedObject();
  if (!obj) {
    rel_.reset();
    t.state = FollowStatus::Lost;
    t.status = "lost: no object in the left image (" + left.message + ")";
    return t;
  }
  if (rel_) {
    const auto [a, b] = solutions(obj->moments, *rel_);
    const double da = cv::norm(a.first - prev1_) + cv::norm(a.second - prev2_);
    const double db = cv::norm(b.first - prev1_) + cv::norm(b.second - prev2_);
    const auto& best = da <= db ? a : b;
    const double jump = std::max(cv::norm(best.first - prev1_), cv::norm(best.second - prev2_));
    if (finitePt(best.first) && finitePt(best.second) && jump <= max_jump_px_) {
      t.valid = true;
      t.p1_px = prev1_ = best.first;
      t.p2_px = prev2_ = best.second;
      t.state = FollowStatus::Tracked;
      t.status = "tracked";
      return t;
    }
    rel_.reset();  // cannot be applied: search again (thesis 5.4)
  }
  *search_out = GraspSearch(params).search(*obj);
  if (ranker_) ranker_(*search_out, *obj);
  *search_ran = true;
  if (const Grasp* g = search_out->selectedGrasp()) {
    rel_ = relativeCoords(obj->moments, g->p1_px, g->p2_px);
    t.valid = t.new_grasp = true;
    t.p1_px = prev1_ = g->p1_px;
    t.p2_px = prev2_ = g->p2_px;
    t.state = FollowStatus::NewGrasp;
    t.status = "new grasp";
  } else {
    t.state = FollowStatus::Lost;
    t.status = "lost: no stable grasp (" + search_out->message + ")";
  }
  return t;
}

TrackedGrasp followExternal(const PerceptionResult& right, const TrackedGrasp& left,
                            const std::optional<RelativeGraspCoords>& relative) {
  TrackedGrasp t;
  if (!left.valid || !relative) {
    t.state = FollowStatus::NoGrasp;
    t.status = "no grasp in the left image";
    return t;
  }
  const ObjectDescription* obj = right.selectedObject();
  if (!obj) {
    t.state = FollowStatus::Lost;
    t.status = "lost: no object in the right image (" + right.message + ")";
    return t;
  }
  const auto [a, b] = solutions(obj->moments, *relative);
  const cv::Point2d dl = left.p2_px - left.p1_px;
  const auto& best = (a.second - a.first).dot(dl) >= (b.second - b.first).dot(dl) ? a : b;
  if (!finitePt(best.first) || !finitePt(best.second)) {
    t.state = FollowStatus::Lost;
    t.status = "lost: translation to the right image failed";
    return t;
  }
  t.valid = true;
  t.new_grasp = left.new_grasp;
  t.p1_px = best.first;
  t.p2_px = best.second;
  t.state = FollowStatus::Translated;
  t.status = "translated";
  return t;
}

}  // namespace gw
