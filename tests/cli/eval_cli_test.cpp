// grasp-cli eval (Jacquard format) and batch search: the real binary on a
// synthetic dataset / folder drawn by the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

using CliRun = gw::test::ProgramRun;
using gw::test::slurp;

/// grasp-cli with `args` (its output captured in a fresh folder; `dir` is the test's own).
CliRun cli(const std::string& /*dir*/, const std::string& args) {
  return gw::test::runProgram(GW_CLI_PATH, args);
}

/// View i: a 200 x 30 bar (gray 230 on 30), true mask, grasps across its middle.
void writeView(const std::string& dir, int i) {
  const std::string base = dir + "/" + std::to_string(i) + "_bar";
  const cv::Point2d c(200 + 5 * i, 150);
  cv::imwrite(base + "_RGB.png",
              gw::test::drawPolygon({400, 300}, gw::test::rotatedRect(c, 200, 30, 0), 230, 30));
  cv::imwrite(base + "_mask.png", gw::test::drawPolygon({400, 300}, gw::test::rotatedRect(c, 200, 30, 0)));
  std::ofstream g(base + "_grasps.txt");
  for (int dx = -40; dx <= 40; dx += 10) g << c.x + dx << ";" << c.y << ";90;40;20\n";
}

TEST(EvalCli, PrintsRowsAndSummaryAndWritesJsonAndCsv) {
  const std::string dir = gw::test::tempDir(), data = dir + "/data";
  std::filesystem::create_directories(data);
  for (int i = 0; i < 3; ++i) writeView(data, i);
  const CliRun r = cli(dir, "eval '" + data + "' --format jacquard --json '" + dir + "/e.json' --csv '" +
                                dir + "/e.csv' --failures '" + dir + "/fail'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("summary: 3 views, top-1 3/3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gripper (px): stroke 0-10000, jaw 9, clearance 5 (the grasp parameters"),
            std::string::npos)
      << r.out;  // the gripper the views were scored with
  const nlohmann::json j = nlohmann::json::parse(slurp(dir + "/e.json"));
  EXPECT_EQ(j["summary"]["success_top1"], 3);
  ASSERT_EQ(j["views"].size(), 3u);
  EXPECT_TRUE(j["views"][0]["top"][0].contains("opening_px"));
  const std::string csv = slurp(dir + "/e.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  const CliRun naive = cli(dir, "eval '" + data + "' --predictor naive --input mask --json -");
  ASSERT_EQ(naive.code, 0) << naive.err;
  EXPECT_EQ(nlohmann::json::parse(naive.out)["predictor"], "naive");
}

TEST(EvalCli, ViewWithoutMaskHasNoSegmentationFigureAndSaysWhyMaskInputFails) {
  const std::string dir = gw::test::tempDir(), data = dir + "/data";
  std::filesystem::create_directories(data);
  writeView(data, 0);
  std::filesystem::remove(data + "/0_bar_mask.png");
  const CliRun r = cli(dir, "eval '" + data + "' --format jacquard --csv '" + dir + "/e.csv'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string row =
      r.out.substr(r.out.find("0_bar"), r.out.find('\n', r.out.find("0_bar")) - r.out.find("0_bar"));
  EXPECT_NE(row.find("      -"), std::string::npos) << row;  // no "-1.000"
  EXPECT_EQ(row.find("-1.0"), std::string::npos) << row;
  EXPECT_EQ(r.out.find("segmentation IoU"), std::string::npos) << r.out;
  EXPECT_NE(slurp(dir + "/e.csv").find(",,"), std::string::npos);  // empty segmentation_iou field
  const CliRun m = cli(dir, "eval '" + data + "' --format jacquard --input mask");
  EXPECT_EQ(m.code, 2) << m.err;  // the only view cannot be evaluated: nothing was measured
  EXPECT_NE(m.out.find("input_error: "), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("0_bar_RGB.png"), std::string::npos) << m.out;
  EXPECT_NE(m.err.find(data + ": no view could be evaluated (1 of 1)"), std::string::npos) << m.err;
}

TEST(EvalCli, ViewsThatCannotBeEvaluatedAreSaidAndAllOfThemIsAnError) {
  const std::string dir = gw::test::tempDir(), data = dir + "/data";
  std::filesystem::create_directories(data);
  writeView(data, 0);
  writeView(data, 1);
  std::filesystem::remove(data + "/1_bar_mask.png");
  const CliRun some = cli(dir, "eval '" + data + "' --format jacquard --input mask --quiet");
  EXPECT_EQ(some.code, 0) << some.err;
  EXPECT_NE(some.err.find("1 of 2 view evaluations could not be made (scored 0); the first: " + data +
                          "/1_bar_RGB.png"),
            std::string::npos)
      << some.err;
  // Leave one object out over a two-point grid: both views of the one object at each point.
  std::filesystem::remove(data + "/0_bar_mask.png");
  const CliRun all = cli(dir, "eval '" + data +
                                  "' --format jacquard --input mask --quiet --leave-one-object-out "
                                  "--grid 'cut_smoothness=10,30' --json -");
  EXPECT_EQ(all.code, 2) << all.err;
  EXPECT_NE(all.err.find(data + ": no view could be evaluated (4 of 4)"), std::string::npos) << all.err;
  EXPECT_EQ(nlohmann::json::parse(all.out)["grid"][0]["score"]["input_errors"], 2) << all.out;
}

TEST(EvalCli, BadDatasetIsExit2NamingTheFolder) {
  const std::string dir = gw::test::tempDir();
  const CliRun r = cli(dir, "eval '" + dir + "/none' --format jacquard");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(dir + "/none"), std::string::npos) << r.err;
  EXPECT_EQ(cli(dir, "eval '" + dir + "' --format cornell").code, 2);
}

TEST(BatchSearchCli, FolderGivesOneJsonLinePerImageAndNamesBadFiles) {
  const std::string dir = gw::test::tempDir(), imgs = dir + "/imgs";
  std::filesystem::create_directories(imgs);
  for (int i = 0; i < 3; ++i)
    cv::imwrite(
        imgs + "/s" + std::to_string(i) + ".png",
        gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 10.0 * i), 220, 30));
  std::ofstream(imgs + "/broken.gif") << "GIF89a garbage";
  const CliRun r = cli(dir, "search '" + imgs + "' --jobs 2");
  EXPECT_EQ(r.code, 2);  // one unreadable file
  EXPECT_NE(r.err.find("broken.gif"), std::string::npos) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::vector<nlohmann::json> rows;
  while (std::getline(in, line)) rows.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(rows.size(), 4u);
  int ok = 0;
  for (const auto& j : rows) ok += j["status"] == "ok";
  EXPECT_EQ(ok, 3);
  EXPECT_TRUE(rows[1]["grasps"][0].contains("rectangle"));
}

TEST(BatchSearchCli, TopKBoundsTheCandidatesWrittenAndAllGraspsWritesEvery) {
  const std::string dir = gw::test::tempDir(), imgs = dir + "/imgs";
  std::filesystem::create_directories(imgs);
  // An L shape: many compatible pairs, so more than 2 candidates.
  const std::vector<cv::Point2d> l_shape{{100, 100}, {400, 100}, {400, 180},
                                         {200, 180}, {200, 380}, {100, 380}};
  for (int i = 0; i < 2; ++i)
    cv::imwrite(imgs + "/l" + std::to_string(i) + ".png",
                gw::test::drawPolygon({480, 480}, l_shape, 220, 30));
  auto firstRow = [&](const std::string& extra) {
    const CliRun r = cli(dir, "search '" + imgs + "' " + extra);
    EXPECT_EQ(r.code, 0) << r.err;
    return nlohmann::json::parse(r.out.substr(0, r.out.find('\n')));
  };
  const nlohmann::json all = firstRow("--all-grasps"), top2 = firstRow("--top-k 2"), def = firstRow("");
  const std::size_t total = all["grasps_total"].get<std::size_t>();
  ASSERT_GT(total, 2u);
  EXPECT_EQ(all["grasps"].size(), total);
  EXPECT_EQ(top2["grasps"].size(), 2u);
  EXPECT_EQ(top2["grasps_total"], total);
  EXPECT_EQ(def["grasps"].size(), std::min<std::size_t>(5, total));
  EXPECT_EQ(top2["grasps"][0], all["grasps"][0]);  // the best first: the selected one
  EXPECT_EQ(top2["selected"], 0);
  EXPECT_EQ(cli(dir, "search '" + imgs + "' --top-k -1").code, 2);
}

}  // namespace
