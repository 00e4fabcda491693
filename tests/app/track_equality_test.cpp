// grasp-cli track runs the workbench's behavior: on the same stereo sequence, every
// frame's left and right grasp points of `grasp-cli track --stereo --json` are those the
// workbench shows (FrameResult::grasp), including the behavior's point order, left/right
// pairing and epipolar snapping.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/program_run.hpp"
#include "workbench_fixture.hpp"

using gw::test::Workbench;

namespace {

void expectSamePoints(const nlohmann::json& cli, const gw::ImageGrasp& gui, const char* side, int frame) {
  SCOPED_TRACE(std::string(side) + " grasp, frame " + std::to_string(frame));
  ASSERT_EQ(cli.is_object(), gui.valid && gui.grasp.has_value()) << gui.status;
  if (!cli.is_object()) return;
  EXPECT_DOUBLE_EQ(cli["p1"][0].get<double>(), gui.p1_px.x);
  EXPECT_DOUBLE_EQ(cli["p1"][1].get<double>(), gui.p1_px.y);
  EXPECT_DOUBLE_EQ(cli["p2"][0].get<double>(), gui.p2_px.x);
  EXPECT_DOUBLE_EQ(cli["p2"][1].get<double>(), gui.p2_px.y);
  EXPECT_DOUBLE_EQ(cli["alpha"][0].get<double>(), gui.grasp->eval.alpha1_deg);
  EXPECT_DOUBLE_EQ(cli["beta"][1].get<double>(), gui.grasp->eval.beta2_deg);
}

}  // namespace

TEST(TrackEquality, CliTrackAndTheWorkbenchGiveTheSameGraspsOnEveryFrame) {
  const std::string dir = gw::test::tempDir();
  const std::string seq = dir + "/wrench_seq", out = dir + "/track.json";
  const int frames = 12;
  const std::string scene = gw::test::sourceDir() + "/samples/scenes/wrench_moving.json";
  const gw::test::ProgramRun render =
      gw::test::runProgram(GW_CLI_PATH, {"render", scene, "--frames", std::to_string(frames), "--out", seq});
  ASSERT_EQ(render.code, 0) << render.out << render.err;
  const gw::test::ProgramRun track =
      gw::test::runProgram(GW_CLI_PATH, {"track", seq, "--stereo", "--json", out});
  ASSERT_EQ(track.code, 0) << track.out << track.err;
  std::ifstream in(out);
  const nlohmann::json rows = nlohmann::json::parse(in);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(frames));

  Workbench b;
  b.open(QString::fromStdString(seq));
  ASSERT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
  int right_tracked = 0;
  for (int f = 0; f < frames; ++f) {
    if (f > 0) b.steps(1);
    const auto r = b.session.playback()->currentFrame();
    ASSERT_NE(r, nullptr);
    ASSERT_EQ(r->frame_index, rows[f]["frame"].get<int>());
    expectSamePoints(rows[f]["left"], r->grasp[0], "left", f);
    expectSamePoints(rows[f]["right"], r->grasp[1], "right", f);
    right_tracked += rows[f]["right"].is_object();
  }
  EXPECT_GE(right_tracked, frames - 2);  // the comparison is about grasps, not empty rows
}
