#pragma once
// Grasp tracking along a sequence of object descriptions, algorithm 5.2 of
// the thesis (5.4), and external grasp tracking between the
// stereo images (thesis 5.4).
//
// Per object description:
//   - nothing tracked yet: grasp search (alg. 5.1); a stable grasp starts the
//     tracking window (status NewGrasp), else Lost;
//   - otherwise the window's grasps are translated to the current object and
//     evaluated from the window's END (most recent first) until one has at most
//     grasp_tolerance failed criteria: the last entry -> Tracked, an earlier
//     one -> FromWindow; the applied entry is moved to the end of the window
//     (the thesis "copies" it; moving it keeps distinct grasps in the window);
//   - none applies: a new search; a stable grasp is appended (NewGrasp);
//   - the search fails too: the last grasp translated to the current object is
//     kept although it fails the tolerance (Unstable); if it cannot even be
//     translated (line missing the contour...) the status is Lost.
// Translation reference: moments and homography-first translate from the
// description on which the entry's grasp was found; homography-previous from
// the last description the entry was applied to. When a translator offers
// alternatives (moments with an ambiguous axis direction), every candidate is
// evaluated and the one with fewest failures, then closest to the entry's last
// points (continuity), is kept.
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "grasp/grasp.hpp"
#include "grasp/grasp_search.hpp"
#include "tracking/tracking_params.hpp"

namespace gw {

enum class TrackingStatus { NewGrasp, Tracked, FromWindow, Unstable, Lost };
/// "new grasp", "tracked", "from window", "unstable", "lost".
inline constexpr auto kTrackingStatusTable =
    makeEnumTable<TrackingStatus>("tracking status", {{TrackingStatus::NewGrasp, "new grasp"},
                                                      {TrackingStatus::Tracked, "tracked"},
                                                      {TrackingStatus::FromWindow, "from window"},
                                                      {TrackingStatus::Unstable, "unstable"},
                                                      {TrackingStatus::Lost, "lost"}});
constexpr const auto& enumTable(TrackingStatus) { return kTrackingStatusTable; }
inline const char* name(TrackingStatus s) { return enumName(s); }

/// One grasp of the tracking window.
struct WindowEntry {
  int id = 0;                                           ///< unique per tracker, in order of creation
  int origin_frame = 0, last_frame = 0;                 ///< frame found / last applied
  std::shared_ptr<const ObjectDescription> origin_obj;  ///< description the grasp was found on
  GraspPoints origin_points;
  std::shared_ptr<const ObjectDescription> last_obj;  ///< last description it was applied to
  GraspPoints last_points;
  int last_failed = 0;  ///< failed criteria when last applied
};

/// What the viewers show of a window entry.
struct WindowSummary {
  int id = 0, origin_frame = 0, last_frame = 0, last_failed = 0;
  cv::Point2d p1_px, p2_px;  ///< last applied position
};

struct TrackingResult {
  int frame = 0;  ///< count of update() calls from 0
  TrackingStatus status = TrackingStatus::Lost;
  bool has_grasp = false;  ///< grasp is valid (all statuses but Lost)
  Grasp grasp;             ///< on the current object: points, evaluation, relative coords
  std::shared_ptr<const ObjectDescription> object;  ///< the current object (for external tracking)
  int window_entry_id = -1;                         ///< id of the entry used (-1 for none)
  int window_position = -1;           ///< its position (0 = oldest) before the update, -1 for a new search
  int attempts = 0;                   ///< window entries translated this frame
  bool searched = false;              ///< a grasp search ran this frame
  std::vector<WindowSummary> window;  ///< window after the update, oldest first
  TranslationResult translation;      ///< of the applied (or last tried) grasp
  std::string message;                ///< human readable summary / reason
};

/// Copyable (the Engine snapshots the behavior state for reprocess()): copies
/// share the immutable descriptions of the window and the stateless translator.
class GraspTracker {
 public:
  explicit GraspTracker(TrackingParams tracking = {}, GraspParams grasp = {});
  void setParams(const TrackingParams& tracking, const GraspParams& grasp);
  const TrackingParams& trackingParams() const { return params_; }

  /// One step of algorithm 5.2 on `obj` (empty: Lost, window kept). If a
  /// search ran and `search_out` is given, the full search result is stored there.
  TrackingResult update(const ObjectDescription& obj, GraspSearchResult* search_out = nullptr);
  void reset();
  /// The next update() applies no window entry (the last one is still translated, as the
  /// Unstable fallback): it searches anew, and a stable selection becomes the window's only
  /// entry (the grasp applied last was found unfit, and the older entries are grasps the
  /// loop already left: the tracker falls back to none of them). For a caller that found
  /// the tracked grasp unfit (pipeline/grasp_readiness.hpp).
  void reselectNext() { reselect_ = true; }
  const std::deque<WindowEntry>& window() const { return window_; }
  /// Reorders a search result before its grasp is taken (`selected` after the call):
  /// the mechanics preset's re-ranking by simulated success
  /// (evaluation/robust_ranking.hpp), injected by the pipeline since core/tracking does
  /// not see the simulator. Empty: the search's own order.
  using SearchRanker = std::function<void(GraspSearchResult&, const ObjectDescription&)>;
  void setRanker(SearchRanker ranker) { ranker_ = std::move(ranker); }

 private:
  struct Candidate {
    bool ok = false;
    Grasp grasp;
    TranslatedGrasp points;
    TranslationResult translation;
  };
  Candidate apply(const WindowEntry& e, const ObjectDescription& obj) const;
  /// Takes window entry i's grasp, translated to this frame as `c`, into `r` (Tracked when it is
  /// the newest entry, else FromWindow) and moves the entry to the window's end.
  void keepWindowGrasp(int i, const Candidate& c, const std::shared_ptr<const ObjectDescription>& obj,
                       TrackingResult& r);
  std::vector<WindowSummary> summary() const;

  TrackingParams params_;
  GraspParams grasp_params_;
  std::shared_ptr<const GraspTranslator> translator_;  ///< stateless: shared by copies
  std::deque<WindowEntry> window_;
  int frame_ = -1;
  int next_id_ = 0;
  SearchRanker ranker_;
  bool reselect_ = false;
};

/// The contact points of a grasp, as the translators take them.
GraspPoints pointsOf(const Grasp& g);
/// Convenience: translation of a Grasp found on ref_obj (thesis 5.3 interface).
inline TranslationResult translateGrasp(const GraspTranslator& t, const Grasp& ref_grasp,
                                        const ObjectDescription& ref_obj,
                                        const ObjectDescription& target_obj) {
  return t.translate(pointsOf(ref_grasp), ref_obj, target_obj);
}

/// Result of translating the tracked (left) grasp to the other (right) image.
struct ExternalTrackingResult {
  TrackingStatus status = TrackingStatus::Lost;  ///< Tracked (within tolerance), Unstable, Lost
  bool has_grasp = false;
  Grasp grasp;  ///< on the right object, with its own evaluation
  TranslationResult translation;
  std::string message;
};

/// External grasp tracking: translation of the left grasp to the right object
/// description (always from the current left description) and evaluation there.
/// The grasp is evaluated at the contour samples nearest to the translated line's
/// crossings (thesis 5.3.3: p'_g1, p'_g2); with `subsample` its points p1_px, p2_px
/// are the crossings themselves, on the polyline between the samples, so that they
/// move continuously with the object (a shape moved by 0.3 px along an edge moves
/// them by 0.3 px, where the nearest sample moves by 0 or by one sample spacing).
///
/// The translation has more than one candidate when the shape is ambiguous (the moments'
/// 180 deg solutions of thesis 5.3.2, the homography's alternatives). Without
/// `pairing_cost` the candidate kept has the fewest failed criteria, then the best quality.
/// With it (the stereo pairing cost of the right points p1, p2 against the left ones, px,
/// target/stereo_pairing.hpp: epipolar rows and equal disparities), the candidates within
/// `grasp_tolerance` failed criteria are ranked by that cost first: on a near-symmetric
/// object the two solutions are equally stable and their quality alternates with the image
/// noise, so the quality would pick the mirrored one on some frames (its points off the
/// left points' epipolar rows: a vertical disparity no motion removes).
using PairingCost = std::function<double(const cv::Point2d& p1_px, const cv::Point2d& p2_px)>;
ExternalTrackingResult trackExternal(const TrackingResult& left, const ObjectDescription& right_obj,
                                     const GraspTranslator& translator, const GraspParams& grasp_params,
                                     int grasp_tolerance, bool subsample = false,
                                     const PairingCost& pairing_cost = {});

}  // namespace gw
