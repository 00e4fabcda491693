#pragma once
// Leave-one-object-out evaluation of the data-chosen constants: the dataset's views are grouped
// by object (Jacquard's view name "<i>_<object>"); for each object O the constants are chosen
// from a small grid by the mean segmentation IoU (or the top-1 success rate, then top-k) over the
// views of the other objects, and O's views are scored with that choice ("held out"). The all-in
// choice is made over every view. Ties keep the first grid point (the grid's order: the first
// axis varies slowest).
#include <functional>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "evaluation/grasp_evaluation.hpp"

namespace gw {

/// What a grid point is chosen by: the mean segmentation IoU (perception constants), or the
/// top-1 success rate with the top-k rate breaking ties (ranking constants, e.g. with the true
/// mask as input, where every IoU is the same).
enum class ChoiceCriterion { Iou, Top1 };
inline constexpr auto kChoiceCriterionTable = makeEnumTable<ChoiceCriterion>(
    "choice criterion", {{ChoiceCriterion::Iou, "iou"}, {ChoiceCriterion::Top1, "top1"}});
constexpr const auto& enumTable(ChoiceCriterion) { return kChoiceCriterionTable; }

/// One constant of the grid: its parameter name and the values tried (parameter text).
struct GridAxis {
  std::string name;
  std::vector<std::string> values;
};

/// Parses "name=v1,v2;name2=w1,w2" (ParameterError naming the bad part; an empty text or an axis
/// without values is an error).
std::vector<GridAxis> parseGrid(const std::string& text);
/// The grid used when none is given: object_threshold_sigma {1.75, 2, 2.5} x cut_smoothness
/// {250, 400, 800} (the graph cut's plateau and its edges, docs/segmentation.md).
std::vector<GridAxis> defaultGrid();
/// Every combination of the axes, as "name=value" assignments (first axis slowest).
std::vector<std::vector<std::pair<std::string, std::string>>> gridPoints(const std::vector<GridAxis>& axes);
/// "name=value, name=value".
std::string gridPointText(const std::vector<std::pair<std::string, std::string>>& point);

/// The object of a view name: what follows the first '_' ("3_ffe7..." -> "ffe7..."); the whole
/// name when it has none.
std::string viewObject(const std::string& view_name);

struct ObjectScore {
  int views = 0;
  double iou = 0;   ///< mean segmentation IoU of the object's views
  double top1 = 0;  ///< fraction of its views with a top-1 success
  double topk = 0;
  int input_errors = 0;  ///< views that could not be evaluated (status input_error), scored 0
};

struct LeaveOneObjectOutRow {
  std::string object;
  int held_out_choice = -1;  ///< grid point chosen on the other objects
  int all_in_choice = -1;    ///< grid point chosen on every object
  ObjectScore held_out, all_in;
};

struct LeaveOneObjectOutResult {
  std::vector<std::string> points;        ///< gridPointText() of each grid point
  std::vector<ObjectScore> point_scores;  ///< each grid point over every view (the sweep)
  std::vector<LeaveOneObjectOutRow> rows;
  ObjectScore held_out, all_in;   ///< over every view (mean IoU over views, success rates)
  std::string first_input_error;  ///< the message of the first view that could not be evaluated
};

/// The choice from the evaluated grid: `per_point[g]` holds the rows of every view (the same
/// views, in the same order) evaluated at grid point g. Pure (tests give it hand-made rows).
LeaveOneObjectOutResult chooseLeaveOneObjectOut(const std::vector<std::vector<ViewEvaluation>>& per_point,
                                                const std::vector<std::string>& point_texts,
                                                ChoiceCriterion criterion = ChoiceCriterion::Iou);

/// Evaluates every grid point on every view, then chooses. `optionsAt` builds the evaluation
/// options from `base` with the point's assignments applied (the CLI's parameter path);
/// `progress` (optional) gets (points done, points).
LeaveOneObjectOutResult leaveOneObjectOut(
    const std::vector<DatasetView>& views, const ParameterSet& base, const std::vector<GridAxis>& axes,
    const std::function<EvaluationOptions(const ParameterSet&)>& optionsAt, int jobs,
    const std::function<void(int, int)>& progress = {}, ChoiceCriterion criterion = ChoiceCriterion::Iou);

}  // namespace gw
