#include "pipeline/frame_csv.hpp"

#include <cstdio>
#include <sstream>

#include "common/file_io.hpp"

namespace gw {
namespace {

std::string fmt(double v, int prec = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", prec, v);
  return buf;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void controlColumns(std::ostringstream& row, const FrameResult& r) {
  const ControlOutput& c = r.control;
  row << fmt(r.time_s);
  for (int k = 0; k < 8; ++k) row << "," << fmt(c.s(k), 9);
  for (int k = 0; k < 8; ++k) row << "," << fmt(c.s_star(k), 9);
  for (int k = 0; k < 6; ++k) row << "," << fmt(c.velocity(k), 9);
  row << "," << fmt(c.error_norm) << "," << fmt(c.pixel_error_px) << "," << toString(c.state) << ","
      << quote(c.state == ControlState::Stopped ? std::string(toString(c.reason)) : "") << ","
      << quote(r.grasp[0].status) << "," << quote(r.grasp[1].status) << "," << fmt(r.robot.position_error_m)
      << "," << fmt(r.robot.yaw_error_deg);
}

void frameColumns(std::ostringstream& row, const FrameResult& r) {
  int stable = 0;
  for (const Grasp& g : r.left_search.grasps) stable += g.eval.stable() ? 1 : 0;
  const Grasp* sel = r.left_search.selectedGrasp();
  row << "," << r.frame_index << "," << (r.reprocessed ? 1 : 0) << ","
      << r.left_perception.binarization.threshold << "," << r.left_perception.objects.size() << ","
      << quote(toString(r.left_perception.status)) << "," << r.right_perception.binarization.threshold << ","
      << r.right_perception.objects.size() << "," << r.left_search.grasps.size() << "," << stable << ","
      << (sel ? fmt(sel->eval.quality) : std::string()) << "," << (r.grasp[0].valid ? 1 : 0) << ","
      << (r.grasp[1].valid ? 1 : 0) << "," << (r.control_ran ? 1 : 0) << "," << fmt(r.timings.total_ms);
  for (const PerceptionResult* p : {&r.left_perception, &r.right_perception})
    row << "," << toString(p->region.region) << ","
        << quote(p->region.full_reason == FullFrameReason::None ? "" : toString(p->region.full_reason));
}

/// Empty cells except on the frame that shows the executed grasp.
void executionColumns(std::ostringstream& row, const FrameResult& r) {
  if (!r.execution) {
    row << ",,,,,";
    return;
  }
  const ExecutionResult& x = r.execution->result;
  const std::string why =
      x.outcome == ExecutionOutcome::Blocked && !x.blocked_by.empty() ? x.blocked_by : x.message;
  row << "," << name(x.outcome) << "," << quote(why) << "," << fmt(r.execution->rotation_deg) << ","
      << fmt(r.execution->translation_m) << "," << fmt(x.epsilon);
}

}  // namespace

const std::string& FrameCsv::header() {
  static const std::string h =
      "time_s,x1l,y1l,x2l,y2l,x1r,y1r,x2r,y2r,x1l_star,y1l_star,x2l_star,y2l_star,x1r_star,y1r_star,x2r_star,"
      "y2r_star,vx_mps,vy_mps,vz_mps,wx_radps,wy_radps,wz_radps,error_norm,pixel_error_px,control_state,"
      "stop_reason,tracking_left,tracking_right,position_error_m,yaw_error_deg,frame,reprocessed,"
      "threshold_left,objects_left,status_left,threshold_right,objects_right,grasps,stable,selected_quality,"
      "left_grasp_valid,right_grasp_valid,control_ran,total_ms,region_left,full_reason_left,region_right,"
      "full_reason_right,execution_outcome,execution_reason,execution_rotation_deg,execution_translation_m,"
      "execution_epsilon\n";
  return h;
}

FrameCsv::FrameCsv() : text_(header()) {}

void FrameCsv::add(const FrameResult& r) {
  std::ostringstream row;
  controlColumns(row, r);
  frameColumns(row, r);
  executionColumns(row, r);
  row << "\n";
  text_ += row.str();
  ++rows_;
}

void FrameCsv::save(const std::string& path) const { writeFileAtomic(path, text_); }

}  // namespace gw
