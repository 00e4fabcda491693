#pragma once
// Grasp search + tracking on the left image and external tracking left -> right
// (thesis 3.2, 5.3-5.4) as used by the closed loop. The grasp is described
// relative to the second-order moments of the object (table 5.1, 5.3.2), which is
// the description the thesis selects for the 4-d.o.f. servo (thesis 6.3.1):
//  - first frame / after a loss: grasp search (algorithm 5.1); the selected grasp is
//    a NEW grasp (the target generator recomputes its target);
//  - next frames: the relative coordinates are applied to the new object's moments;
//    of the two solutions of the 180-degree axis ambiguity the one closest to the
//    previous grasp points is kept (continuity);
//  - right image: the left grasp's relative coordinates applied to the right
//    object's moments; of the two solutions the one whose p1->p2 direction agrees
//    with the left image is kept.
// The tracker is copyable (the Engine snapshots it for reprocess()).
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "grasp/grasp.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"
#include "tracking/grasp_tracker.hpp"

namespace gw {

/// What happened to the grasp followed in one image this frame. Lost stops the robot
/// with StopReason::TrackingLost; NoGrasp (nothing to follow yet) stops it with NoGrasp.
enum class FollowStatus { NoGrasp, NewGrasp, Tracked, FromWindow, Unstable, Translated, Lost };
inline constexpr auto kFollowStatusTable =
    makeEnumTable<FollowStatus>("follow status", {{FollowStatus::NoGrasp, "no grasp"},
                                                  {FollowStatus::NewGrasp, "new grasp"},
                                                  {FollowStatus::Tracked, "tracked"},
                                                  {FollowStatus::FromWindow, "from window"},
                                                  {FollowStatus::Unstable, "unstable"},
                                                  {FollowStatus::Translated, "translated"},
                                                  {FollowStatus::Lost, "lost"}});
constexpr const auto& enumTable(FollowStatus) { return kFollowStatusTable; }
/// The FollowStatus of a tracker status (algorithm 5.2).
FollowStatus followStatus(TrackingStatus s);

/// The grasp followed in one image this frame.
struct TrackedGrasp {
  bool valid = false;
  bool new_grasp = false;  ///< selected by a search this frame
  cv::Point2d p1_px, p2_px;
  FollowStatus state = FollowStatus::NoGrasp;
  std::string status;  ///< the state with its reason, shown to the user: "new grasp", "tracked", "lost: ..."
  /// The grasp at p1_px, p2_px with its descriptions and evaluation (thesis 5.2.5-5.2.6), in
  /// this p1/p2 order, on the image's selected object; set by algorithm 5.2's tracking (left)
  /// and the external tracking (right), absent with the moments follower.
  std::optional<Grasp> grasp;
};

class GraspFollower {
 public:
  /// Left image: search or track. `search_out` receives the search result when a search ran.
  TrackedGrasp update(const PerceptionResult& left, const GraspParams& params, GraspSearchResult* search_out,
                      bool* search_ran);
  void reset() { rel_.reset(); }
  /// As GraspTracker::setRanker: reorders each search result before its grasp is taken.
  void setRanker(GraspTracker::SearchRanker ranker) { ranker_ = std::move(ranker); }
  bool hasGrasp() const { return rel_.has_value(); }
  /// The followed grasp relative to the object's moments (table 5.1), if any.
  const std::optional<RelativeGraspCoords>& relative() const { return rel_; }

 private:
  std::optional<RelativeGraspCoords> rel_;
  cv::Point2d prev1_, prev2_;
  double max_jump_px_ = 60;  ///< a tracked point moving more than this between frames = lost
  GraspTracker::SearchRanker ranker_;
};

/// Right image: the left grasp's relative coordinates `relative` (GraspFollower::relative())
/// applied to the right object's moments; of the two solutions the one whose p1->p2
/// direction agrees with the left image is kept.
TrackedGrasp followExternal(const PerceptionResult& right, const TrackedGrasp& left,
                            const std::optional<RelativeGraspCoords>& relative);

}  // namespace gw
