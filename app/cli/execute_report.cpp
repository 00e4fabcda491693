#include "execute_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "grasp_json.hpp"

namespace gw::cli {
namespace {

double round6(double v) { return std::isfinite(v) ? std::round(v * 1e6) / 1e6 : 0.0; }

nlohmann::json contactsJson(const std::vector<ExecutionContact>& ks) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& k : ks)
    a.push_back({{"jaw", k.jaw + 1},
                 {"point", pointJson(k.point_px)},
                 {"normal", {round6(k.normal.x), round6(k.normal.y)}},
                 {"on_pad_face", k.on_pad_face}});
  return a;
}

nlohmann::json traceJson(const std::vector<ExecutionStep>& steps) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& s : steps)
    a.push_back({{"phase", s.phase},
                 {"half_opening_px", {round6(s.half_opening1_px), round6(s.half_opening2_px)}},
                 {"rotation_deg", round6(s.pose.rotation_deg)},
                 {"translation_px", pointJson(s.pose.translation_px)},
                 {"contacts", contactsJson(s.contacts)}});
  return a;
}

}  // namespace

nlohmann::json executionJson(const GraspExecution& ex, const ExecutedGraspSource& src, const GraspParams& gp,
                             const ExecutionParams& ep, bool trace) {
  const ExecutionResult& r = ex.result;
  nlohmann::json j;
  j["grasp"] = {{"source", src.kind},
                {"center", pointJson(ex.grasp.center_px)},
                {"angle_deg", round6(ex.grasp.angle_deg)},
                {"opening_px", round6(ex.grasp.opening_px)}};
  if (src.index >= 0) j["grasp"]["index"] = src.index;
  j["gripper"] = {{"min_opening_px", round6(gp.min_opening_px)},
                  {"max_opening_px", round6(gp.max_opening_px)},
                  {"jaw_width_px", round6(gp.finger_width_px)},
                  {"clearance_px", round6(gp.clearance_px)}};
  j["mu"] = round6(r.mu);
  j["outcome"] = name(r.outcome);
  j["message"] = r.message;
  if (r.outcome == ExecutionOutcome::Blocked) j["blocked_by"] = r.blocked_by;
  j["rotation_deg"] = round6(r.pose.rotation_deg);
  j["translation_px"] = pointJson(r.pose.translation_px);
  j["contacts"] = contactsJson(r.contacts);
  nlohmann::json touches = nlohmann::json::array();
  for (int k = 0; k < 2; ++k) {
    const FirstTouch& t = r.first_touch[static_cast<std::size_t>(k)];
    nlohmann::json e = {{"jaw", k + 1}, {"touched", t.touched}};
    if (t.touched) e["point"] = pointJson(t.point_px), e["half_opening_px"] = round6(t.half_opening_px);
    touches.push_back(e);
  }
  j["first_touch"] = touches;
  j["final_opening_px"] = round6(r.final_opening_px);
  j["epsilon"] = round6(r.epsilon);
  j["steps"] = r.trace.size();
  if (ex.robust) {
    const RobustSuccess& rs = *ex.robust;
    j["success_probability"] = round6(rs.probability);
    nlohmann::json by;
    for (std::size_t i = 0; i < rs.by_outcome.size(); ++i)
      by[name(static_cast<ExecutionOutcome>(i))] = rs.by_outcome[i];
    j["robust"] = {{"samples", rs.samples}, {"seed", ep.seed}, {"holds", rs.holds}, {"by_outcome", by}};
  }
  if (trace) j["trace"] = traceJson(r.trace);
  return j;
}

void printExecutionSummary(std::ostream& out, const std::string& image, const GraspExecution& ex,
                           const ExecutedGraspSource& src, const ExecutionParams& ep) {
  const ExecutionResult& r = ex.result;
  const auto p = [](cv::Point2d q) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "(" << q.x << ", " << q.y << ")";
    return s.str();
  };
  out << std::fixed << std::setprecision(2);
  out << image << ": "
      << (src.kind == "search" ? "candidate " + std::to_string(src.index) : std::string("grasp"))
      << " centre " << p(ex.grasp.center_px) << ", closing at " << ex.grasp.angle_deg << " deg, opening "
      << ex.grasp.opening_px << " px, mu " << r.mu << "\n";
  for (int k = 0; k < 2; ++k) {
    const FirstTouch& t = r.first_touch[static_cast<std::size_t>(k)];
    if (t.touched)
      out << "  jaw " << k + 1 << " touches at " << p(t.point_px) << ", " << t.half_opening_px
          << " px from the centre\n";
  }
  out << "  closing: " << r.trace.size() << " steps, object turned " << r.pose.rotation_deg << " deg, moved "
      << p(r.pose.translation_px) << " px, final opening " << r.final_opening_px << " px\n";
  out << "  verdict: " << name(r.outcome);
  if (r.outcome == ExecutionOutcome::Holds) out << " (epsilon " << std::setprecision(4) << r.epsilon << ")";
  out << " - " << r.message << "\n";
  if (ex.robust)
    out << "  success probability: " << std::setprecision(3) << ex.robust->probability << " ("
        << ex.robust->holds << " of " << ex.robust->samples << " perturbed draws hold, seed " << ep.seed
        << ")\n";
}

}  // namespace gw::cli
