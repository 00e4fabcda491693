#include "evaluation/leave_one_object_out.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "common/error.hpp"

namespace gw {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(trim(part));
  return out;
}

/// Mean IoU and success rates of the rows whose object is (or is not, `keep` false) `object`
/// ("" = every row).
ObjectScore scoreOf(const std::vector<ViewEvaluation>& rows, const std::string& object, bool keep) {
  ObjectScore s;
  for (const ViewEvaluation& r : rows) {
    if (!object.empty() && (viewObject(r.name) == object) != keep) continue;
    ++s.views;
    s.iou += std::max(0.0, r.segmentation_iou);
    s.top1 += r.success_top1 ? 1 : 0;
    s.topk += r.success_topk ? 1 : 0;
    s.input_errors += r.status == "input_error" ? 1 : 0;
  }
  if (s.views > 0) s.iou /= s.views, s.top1 /= s.views, s.topk /= s.views;
  return s;
}

/// The grid point of the best score by `criterion` on the views selected as in scoreOf()
/// (first on ties).
int bestPoint(const std::vector<std::vector<ViewEvaluation>>& per_point, const std::string& object, bool keep,
              ChoiceCriterion criterion) {
  int best = -1;
  ObjectScore b;
  const auto better = [criterion](const ObjectScore& x, const ObjectScore& y) {
    if (criterion == ChoiceCriterion::Iou) return x.iou > y.iou;
    return x.top1 > y.top1 || (x.top1 == y.top1 && x.topk > y.topk);
  };
  for (std::size_t g = 0; g < per_point.size(); ++g) {
    const ObjectScore s = scoreOf(per_point[g], object, keep);
    if (best < 0 || better(s, b)) b = s, best = static_cast<int>(g);
  }
  return best;
}

}  // namespace

std::vector<GridAxis> parseGrid(const std::string& text) {
  std::vector<GridAxis> axes;
  for (const std::string& part : split(text, ';')) {
    if (part.empty()) continue;
    const auto eq = part.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ParameterError("grid '" + part + "': expected name=value,value,...");
    GridAxis a{trim(part.substr(0, eq)), {}};
    for (const std::string& v : split(part.substr(eq + 1), ','))
      if (!v.empty()) a.values.push_back(v);
    if (a.values.empty()) throw ParameterError("grid '" + part + "': no value");
    axes.push_back(std::move(a));
  }
  if (axes.empty()) throw ParameterError("grid '" + text + "': no axis");
  return axes;
}

std::vector<GridAxis> defaultGrid() {
  return {{"object_threshold_sigma", {"1.75", "2", "2.5"}}, {"cut_smoothness", {"250", "400", "800"}}};
}

std::vector<std::vector<std::pair<std::string, std::string>>> gridPoints(const std::vector<GridAxis>& axes) {
  std::vector<std::vector<std::pair<std::string, std::string>>> points(1);
  for (const GridAxis& a : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points)
      for (const std::string& v : a.values) {
        next.push_back(p);
        next.back().emplace_back(a.name, v);
      }
    points = std::move(next);
  }
  return points;
}

std::string gridPointText(const std::vector<std::pair<std::string, std::string>>& point) {
  std::string s;
  for (const auto& [name, value] : point) s += (s.empty() ? "" : ", ") + name + "=" + value;
  return s;
}

std::string viewObject(const std::string& name) {
  const auto u = name.find('_');
  return u == std::string::npos ? name : name.substr(u + 1);
}

LeaveOneObjectOutResult chooseLeaveOneObjectOut(const std::vector<std::vector<ViewEvaluation>>& per_point,
                                                const std::vector<std::string>& point_texts,
                                                ChoiceCriterion criterion) {
  LeaveOneObjectOutResult r;
  r.points = point_texts;
  for (const auto& rows : per_point) {
    r.point_scores.push_back(scoreOf(rows, "", true));
    for (const ViewEvaluation& v : rows)
      if (v.status == "input_error" && r.first_input_error.empty()) r.first_input_error = v.message;
  }
  if (per_point.empty()) return r;
  std::vector<std::string> objects;
  for (const ViewEvaluation& v : per_point.front())
    if (std::find(objects.begin(), objects.end(), viewObject(v.name)) == objects.end())
      objects.push_back(viewObject(v.name));
  const int all_in = bestPoint(per_point, "", true, criterion);
  std::vector<ViewEvaluation> held_rows;
  for (const std::string& o : objects) {
    LeaveOneObjectOutRow row;
    row.object = o;
    row.all_in_choice = all_in;
    row.held_out_choice = objects.size() > 1 ? bestPoint(per_point, o, false, criterion) : all_in;
    row.all_in = scoreOf(per_point[static_cast<std::size_t>(all_in)], o, true);
    row.held_out = scoreOf(per_point[static_cast<std::size_t>(row.held_out_choice)], o, true);
    for (const ViewEvaluation& v : per_point[static_cast<std::size_t>(row.held_out_choice)])
      if (viewObject(v.name) == o) held_rows.push_back(v);
    r.rows.push_back(std::move(row));
  }
  r.all_in = scoreOf(per_point[static_cast<std::size_t>(all_in)], "", true);
  r.held_out = scoreOf(held_rows, "", true);
  return r;
}

LeaveOneObjectOutResult leaveOneObjectOut(
    const std::vector<DatasetView>& views, const ParameterSet& base, const std::vector<GridAxis>& axes,
    const std::function<EvaluationOptions(const ParameterSet&)>& optionsAt, int jobs,
    const std::function<void(int, int)>& progress, ChoiceCriterion criterion) {
  const auto points = gridPoints(axes);
  std::vector<std::vector<ViewEvaluation>> per_point;
  std::vector<std::string> texts;
  for (std::size_t g = 0; g < points.size(); ++g) {
    ParameterSet set = base;
    for (const auto& [name, value] : points[g]) set.setFromText(name, value);
    per_point.push_back(evaluateViews(views, optionsAt(set), jobs));
    texts.push_back(gridPointText(points[g]));
    if (progress) progress(static_cast<int>(g + 1), static_cast<int>(points.size()));
  }
  return chooseLeaveOneObjectOut(per_point, texts, criterion);
}

}  // namespace gw
