#include "tracking/grasp_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace gw {
namespace {

/// Evaluates the primary and alternative translations; returns the index of the
/// best (fewest failures, then smallest `distance`, then quality) or -1.
template <class Dist>
int pickCandidate(const TranslationResult& tr, const ObjectDescription& obj, const GraspParams& gp,
                  Dist distance, std::vector<Grasp>& grasps, std::vector<TranslatedGrasp>& all) {
  all.clear();
  grasps.clear();
  all.push_back(tr.grasp);
  for (const auto& a : tr.alternatives) all.push_back(a);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  const QualityFrame frame = qualityFrame(obj);  // shared by the candidates (same object)
  for (std::size_t i = 0; i < all.size(); ++i) {
    grasps.push_back(makeGrasp(obj, all[i].points.p1, all[i].points.p2, gp, frame));
    if (all[i].points.p1 == all[i].points.p2) continue;
    const Grasp& g = grasps.back();
    const double d = distance(all[i]);
    if (best < 0) {
      best = static_cast<int>(i);
      best_d = d;
      continue;
    }
    const Grasp& b = grasps[static_cast<std::size_t>(best)];
    if (g.eval.failed_count < b.eval.failed_count ||
        (g.eval.failed_count == b.eval.failed_count &&
         (d < best_d - 1e-9 || (std::abs(d - best_d) <= 1e-9 && g.eval.quality < b.eval.quality)))) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

/// The candidate with the fewest failed criteria beyond `tolerance`, then the lowest
/// pairing cost of its points (the crossings, TranslatedGrasp::points), then the best
/// quality (trackExternal's doc); -1 when every candidate's points coincide.
int pickPaired(const TranslationResult& tr, const ObjectDescription& obj, const GraspParams& gp,
               int tolerance, const PairingCost& cost, std::vector<Grasp>& grasps,
               std::vector<TranslatedGrasp>& all) {
  pickCandidate(
      tr, obj, gp, [](const TranslatedGrasp&) { return 0.0; }, grasps, all);
  int best = -1;
  double best_cost = 0;
  int best_excess = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].points.p1 == all[i].points.p2) continue;
    const Grasp& g = grasps[i];
    const int excess = std::max(0, g.eval.failed_count - tolerance);
    double c = cost(all[i].points.p1_px, all[i].points.p2_px);
    if (!std::isfinite(c)) c = std::numeric_limits<double>::max();
    const bool better =
        best < 0 || excess < best_excess ||
        (excess == best_excess &&
         (c < best_cost - 1e-9 || (std::abs(c - best_cost) <= 1e-9 &&
                                   g.eval.quality < grasps[static_cast<std::size_t>(best)].eval.quality)));
    if (better) best = static_cast<int>(i), best_cost = c, best_excess = excess;
  }
  return best;
}

}  // namespace

GraspPoints pointsOf(const Grasp& g) { return GraspPoints{g.p1_loc, g.p2_loc, g.p1_px, g.p2_px}; }

GraspTracker::GraspTracker(TrackingParams tracking, GraspParams grasp) { setParams(tracking, grasp); }

void GraspTracker::setParams(const TrackingParams& tracking, const GraspParams& grasp) {
  params_ = tracking;
  grasp_params_ = grasp;
  translator_ = makeTranslator(params_);
  while (static_cast<int>(window_.size()) > std::max(1, params_.tracking_window)) window_.pop_front();
}

void GraspTracker::reset() {
  window_.clear();
  frame_ = -1;
  next_id_ = 0;
  reselect_ = false;
}

GraspTracker::Candidate GraspTracker::apply(const WindowEntry& e, const ObjectDescription& obj) const {
  Candidate c;
  const bool previous = params_.method == TranslationMethod::Homography &&
                        params_.homography_reference == HomographyReference::Previous;
  const ObjectDescription& ref = previous ? *e.last_obj : *e.origin_obj;
  const GraspPoints& pts = previous ? e.last_points : e.origin_points;
  c.translation = translator_->translate(pts, ref, obj);
  if (!c.translation.ok) return c;
  std::vector<Grasp> grasps;
  std::vector<TranslatedGrasp> all;
  const int best = pickCandidate(
      c.translation, obj, grasp_params_,
      [&](const TranslatedGrasp& t) {
        return cv::norm(t.points.p1_px - e.last_points.p1_px) +
               cv::norm(t.points.p2_px - e.last_points.p2_px);
      },
      grasps, all);
  if (best < 0) {
    c.translation.ok = false;
    c.translation.reason = TranslationFailure::GraspLineMissesContour;
    c.translation.message = "translated grasp points coincide on the target contour";
    return c;
  }
  c.ok = true;
  c.grasp = grasps[static_cast<std::size_t>(best)];
  c.points = all[static_cast<std::size_t>(best)];
  c.translation.grasp = c.points;
  return c;
}

std::vector<WindowSummary> GraspTracker::summary() const {
  std::vector<WindowSummary> s;
  for (const auto& e : window_)
    s.push_back(
        {e.id, e.origin_frame, e.last_frame, e.last_failed, e.last_points.p1_px, e.last_points.p2_px});
  return s;
}

void GraspTracker::keepWindowGrasp(int i, const Candidate& c,
                                   const std::shared_ptr<const ObjectDescription>& obj, TrackingResult& r) {
  const bool newest = i == static_cast<int>(window_.size()) - 1;
  WindowEntry e = window_[static_cast<std::size_t>(i)];
  window_.erase(window_.begin() + i);
  e.last_obj = obj;
  e.last_points = c.points.points;
  e.last_frame = r.frame;
  e.last_failed = c.grasp.eval.failed_count;
  window_.push_back(e);
  r.status = newest ? TrackingStatus::Tracked : TrackingStatus::FromWindow;
  r.has_grasp = true;
  r.grasp = c.grasp;
  r.window_entry_id = e.id;
  r.window_position = i;
  r.translation = c.translation;
  std::ostringstream s;
  s << name(r.status) << " (window entry " << e.id << ", " << c.grasp.eval.failed_count << " failed"
    << (c.grasp.eval.failed_count ? ": " + c.grasp.eval.reasons() : std::string()) << ")";
  r.message = s.str();
  r.window = summary();
}

TrackingResult GraspTracker::update(const ObjectDescription& obj, GraspSearchResult* search_out) {
  TrackingResult r;
  r.frame = ++frame_;
  if (obj.empty() || obj.external().size() < 3) {
    r.status = TrackingStatus::Lost;
    r.message = "no object";
    r.window = summary();
    return r;
  }
  auto cur = std::make_shared<const ObjectDescription>(obj);
  r.object = cur;
  const int tol = params_.grasp_tolerance;
  Candidate last;
  const int n = static_cast<int>(window_.size());
  const bool reselect = std::exchange(reselect_, false);
  for (int i = n - 1; i >= 0; --i) {
    ++r.attempts;
    Candidate c = apply(window_[static_cast<std::size_t>(i)], obj);
    if (i == n - 1) last = c;
    if (reselect) break;  // only the fallback is needed
    if (!c.ok || c.grasp.eval.failed_count > tol) continue;
    keepWindowGrasp(i, c, cur, r);
    return r;
  }

  GraspSearchResult search = searchGrasps(obj, grasp_params_);
  if (ranker_) ranker_(search, obj);
  r.searched = true;
  if (const Grasp* g = search.selectedGrasp()) {
    WindowEntry e;
    e.id = next_id_++;
    e.origin_frame = e.last_frame = r.frame;
    e.origin_obj = e.last_obj = cur;
    e.origin_points = e.last_points = pointsOf(*g);
    e.last_failed = g->eval.failed_count;
    if (reselect) window_.clear();  // the unfit grasp and the grasps left before it leave the window
    window_.push_back(e);
    while (static_cast<int>(window_.size()) > std::max(1, params_.tracking_window)) window_.pop_front();
    r.status = TrackingStatus::NewGrasp;
    r.has_grasp = true;
    r.grasp = *g;
    r.window_entry_id = e.id;
    r.message = n == 0     ? "new grasp from the first search"
                : reselect ? "new grasp from a search: the tracked grasp was found unfit"
                           : "no window grasp applies (last: " +
                                 (last.ok ? last.grasp.eval.reasons() : last.translation.message) +
                                 "): new grasp from a search";
  } else if (n > 0 && last.ok) {
    r.status = TrackingStatus::Unstable;
    r.has_grasp = true;
    r.grasp = last.grasp;
    r.window_entry_id = window_.back().id;
    r.window_position = n - 1;
    r.translation = last.translation;
    r.message = "unstable: last grasp kept (" + last.grasp.eval.reasons() + "); search: " + search.message;
  } else {
    r.status = TrackingStatus::Lost;
    r.translation = last.translation;
    r.message = n == 0 ? "lost: no stable grasp: " + search.message
                       : "lost: last grasp not translatable (" + last.translation.message +
                             "); search: " + search.message;
  }
  if (search_out) *search_out = std::move(search);
  r.window = summary();
  return r;
}

ExternalTrackingResult trackExternal(const TrackingResult& left, const ObjectDescription& right_obj,
                                     const GraspTranslator& translator, const GraspParams& grasp_params,
                                     int grasp_tolerance, bool subsample, const PairingCost& pairing_cost) {
  ExternalTrackingResult r;
  if (!left.has_grasp || !left.object) {
    r.message = "lost: no grasp on the left image";
    return r;
  }
  if (right_obj.empty()) {
    r.message = "lost: no object on the right image";
    return r;
  }
  r.translation = translator.translate(pointsOf(left.grasp), *left.object, right_obj);
  if (!r.translation.ok) {
    r.message = "lost: " + r.translation.message;
    return r;
  }
  std::vector<Grasp> grasps;
  std::vector<TranslatedGrasp> all;
  const int best = pairing_cost ? pickPaired(r.translation, right_obj, grasp_params, grasp_tolerance,
                                             pairing_cost, grasps, all)
                                : pickCandidate(
                                      r.translation, right_obj, grasp_params,
                                      [](const TranslatedGrasp&) { return 0.0; }, grasps, all);
  if (best < 0) {
    r.message = "lost: translated grasp points coincide on the right contour";
    return r;
  }
  r.has_grasp = true;
  r.grasp = grasps[static_cast<std::size_t>(best)];
  r.translation.grasp = all[static_cast<std::size_t>(best)];
  if (subsample) {  // the crossings of the polyline, between its samples
    r.grasp.p1_px = r.translation.grasp.points.p1_px;
    r.grasp.p2_px = r.translation.grasp.points.p2_px;
  }
  r.status =
      r.grasp.eval.failed_count <= grasp_tolerance ? TrackingStatus::Tracked : TrackingStatus::Unstable;
  r.message = std::string(name(r.status)) +
              (r.grasp.eval.failed_count ? " (" + r.grasp.eval.reasons() + ")" : std::string());
  return r;
}

}  // namespace gw
