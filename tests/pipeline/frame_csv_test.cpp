// FrameCsv: the one per-frame CSV writer (grasp-cli servo --csv, workbench export):
// header, one row per result with the known values in their columns, quoting.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "pipeline/frame_csv.hpp"

namespace gw {
namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(FrameCsv, HeaderThenOneRowPerFrameWithTheValuesInTheirColumns) {
  FrameResult r;
  r.frame_index = 7;
  r.time_s = 0.28;
  for (int k = 0; k < 8; ++k) {
    r.control.s(k) = 100 + k;
    r.control.s_star(k) = 200 + k;
  }
  r.control.velocity << 0.01, -0.02, 0.03, 0.1, -0.2, 0.3;
  r.control.state = ControlState::Stopped;
  r.control.reason = StopReason::TrackingLost;
  r.grasp[0].status = "lost: \"left\" object";
  r.grasp[0].valid = false;
  r.grasp[1].valid = true;
  r.control_ran = true;
  r.timings.total_ms = 12.5;
  FrameCsv csv;
  EXPECT_EQ(csv.rows(), 0);
  csv.add(r);
  r.frame_index = 8;
  r.reprocessed = true;
  csv.add(r);
  EXPECT_EQ(csv.rows(), 2);

  const auto ls = lines(csv.text());
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_EQ(ls[0] + "\n", FrameCsv::header());
  const auto head = splitCsvLine(ls[0]);
  const auto row = splitCsvLine(ls[1]);
  ASSERT_EQ(row.size(), head.size());
  auto col = [&](const std::vector<std::string>& cells, const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    EXPECT_NE(it, head.end()) << name;
    return it == head.end() ? std::string() : cells[static_cast<std::size_t>(it - head.begin())];
  };
  EXPECT_EQ(head.front(), "time_s");
  EXPECT_EQ(col(row, "time_s"), "0.28");
  EXPECT_EQ(col(row, "x1l"), "100");
  EXPECT_EQ(col(row, "y2r"), "107");
  EXPECT_EQ(col(row, "x1l_star"), "200");
  EXPECT_EQ(col(row, "vy_mps"), "-0.02");
  EXPECT_EQ(col(row, "wz_radps"), "0.3");
  EXPECT_EQ(col(row, "control_state"), toString(ControlState::Stopped));
  EXPECT_EQ(col(row, "stop_reason"), toString(StopReason::TrackingLost));
  EXPECT_EQ(col(row, "tracking_left"), "lost: \"left\" object");  // quotes survive
  EXPECT_EQ(col(row, "frame"), "7");
  EXPECT_EQ(col(row, "reprocessed"), "0");
  EXPECT_EQ(col(row, "left_grasp_valid"), "0");
  EXPECT_EQ(col(row, "right_grasp_valid"), "1");
  EXPECT_EQ(col(row, "control_ran"), "1");
  EXPECT_EQ(col(row, "selected_quality"), "");  // no grasp selected
  EXPECT_EQ(col(row, "total_ms"), "12.5");
  EXPECT_EQ(col(splitCsvLine(ls[2]), "reprocessed"), "1");
}

TEST(FrameCsv, StopReasonIsEmptyUnlessStopped) {
  FrameResult r;
  r.control.state = ControlState::Moving;
  r.control.reason = StopReason::TrackingLost;
  FrameCsv csv;
  csv.add(r);
  const auto ls = lines(csv.text());
  const auto head = splitCsvLine(ls[0]), row = splitCsvLine(ls[1]);
  const auto it = std::find(head.begin(), head.end(), "stop_reason");
  ASSERT_NE(it, head.end());
  EXPECT_EQ(row[static_cast<std::size_t>(it - head.begin())], "");
}

}  // namespace
}  // namespace gw
