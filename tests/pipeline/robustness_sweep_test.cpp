// Robustness experiments: the closed-loop experiment over noise x lambda
// and the grasp-search experiment over noise x blur are reproducible from their seed
// (equal tables and per-run CSV twice, with 1 or 2 threads), draw their start poses
// inside the given range, and refuse bad options with a message naming the option.
#include <gtest/gtest.h>

#include <atomic>

#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "pipeline/robustness_sweep.hpp"
#include "pipeline/search_robustness.hpp"
#include "pipeline/sweep_stats.hpp"
#include "simulation/scene.hpp"
#include "support/test_support.hpp"

namespace {

using namespace gw;

RobustnessOptions tinyLoop() {
  RobustnessOptions o;
  o.scene_path = gw::test::sourceDir() + "/samples/scenes/default.json";
  o.runs = 2;
  o.noise_gray = {0, 3};
  o.lambdas_per_s = {1.5};
  o.frame_budget = 40;  // the table's content matters here, not convergence
  o.seed = 7;
  return o;
}

TEST(RobustnessSweep, SameSeedGivesTheSameTableTwiceWhateverTheThreads) {
  RobustnessOptions o = tinyLoop();
  const std::vector<SweepRun> a = runRobustness(o);
  o.jobs = 2;
  const std::vector<SweepRun> b = runRobustness(o);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(robustnessRunsCsv(a), robustnessRunsCsv(b));
  EXPECT_EQ(robustnessTable(summarizeRobustness(o, a)), robustnessTable(summarizeRobustness(o, b)));
  const std::vector<RobustnessSetting> t = summarizeRobustness(o, a);
  ASSERT_EQ(t.size(), 2u);
  for (const RobustnessSetting& s : t) {
    EXPECT_EQ(s.runs, 2);
    int counted = 0;
    for (const auto& [k, v] : s.stop_reasons) counted += v;
    EXPECT_EQ(counted, 2);
  }
  o.seed = 8;  // another seed: other start poses
  EXPECT_NE(robustnessRunsCsv(runRobustness(o)), robustnessRunsCsv(a));
}

TEST(RobustnessSweep, StartPosesStayInsideTheRangeAroundTheScenesStart) {
  RobustnessOptions o = tinyLoop();
  o.runs = 50;
  o.range_x_m = 0.01, o.range_y_m = 0.02, o.range_z_m = 0.005, o.range_yaw_deg = 30;
  const Eigen::Isometry3d w0 = loadScene(o.scene_path).wMe0;
  const double yaw0 = std::atan2(w0.linear()(1, 0), w0.linear()(0, 0)) * 180 / M_PI;
  const std::vector<SweepCase> cases = robustnessCases(o);
  ASSERT_EQ(cases.size(), 100u);
  double max_dx = 0;
  for (const SweepCase& c : cases) {
    EXPECT_LE(std::abs(c.start_x_m - w0.translation().x()), 0.01);
    EXPECT_LE(std::abs(c.start_y_m - w0.translation().y()), 0.02);
    EXPECT_LE(std::abs(c.start_z_m - w0.translation().z()), 0.005);
    EXPECT_LE(std::abs(c.start_yaw_deg - yaw0), 30);
    max_dx = std::max(max_dx, std::abs(c.start_x_m - w0.translation().x()));
    EXPECT_EQ(c.scene_path, o.scene_path);
  }
  EXPECT_GT(max_dx, 0.008);  // the range is used, not a constant start
  EXPECT_EQ(cases[0].seed, 7u);
  EXPECT_EQ(cases[50].seed, 57u);
  EXPECT_EQ(cases[50].noise_sigma_gray, 3);
}

TEST(RobustnessSweep, CancelStopsBetweenRuns) {
  RobustnessOptions o = tinyLoop();
  std::atomic<bool> cancel{false};
  int seen = 0;
  const std::vector<SweepRun> runs = runRobustness(o, &cancel, [&](int done, int total) {
    EXPECT_EQ(total, 4);
    seen = done;
    if (done == 1) cancel = true;
  });
  EXPECT_EQ(runs.size(), 1u);
  EXPECT_EQ(seen, 1);
}

TEST(RobustnessSweep, BadOptionsAreNamed) {
  struct Bad {
    const char* what;
    std::function<void(RobustnessOptions&)> edit;
  };
  const std::vector<Bad> bad = {
      {"--runs", [](RobustnessOptions& o) { o.runs = 0; }},
      {"--noise",
       [](RobustnessOptions& o) {
         o.noise_gray = {1, -2};
       }},
      {"--lambda", [](RobustnessOptions& o) { o.lambdas_per_s = {0}; }},
      {"--start-range", [](RobustnessOptions& o) { o.range_y_m = -0.1; }},
      {"--start-range", [](RobustnessOptions& o) { o.range_yaw_deg = 200; }},
      {"--dof", [](RobustnessOptions& o) { o.dof = 5; }},
  };
  EXPECT_EQ(tinyLoop().validate(), "");
  for (const Bad& b : bad) {
    SCOPED_TRACE(b.what);
    RobustnessOptions o = tinyLoop();
    b.edit(o);
    EXPECT_NE(o.validate().find(b.what), std::string::npos) << o.validate();
  }
}

TEST(SearchRobustness, CleanImageFindsTheCleanGraspAndNoiseIsReproducible) {
  SearchRobustnessOptions o;
  o.input_path = gw::test::sourceDir() + "/samples/scenes/default.json";
  o.runs = 3;
  o.noise_gray = {0, 6};
  o.blur_px = {0, 1.5};
  o.seed = 3;
  ParameterSet params(PerceptionParams::specs());
  params.add(GraspParams::specs());
  const std::vector<SearchRun> a = runSearchRobustness(o, params);
  ASSERT_EQ(a.size(), 12u);
  for (int k = 0; k < 3; ++k) {  // noise 0, blur 0: the clean image itself
    EXPECT_TRUE(a[static_cast<std::size_t>(k)].success) << a[static_cast<std::size_t>(k)].status;
    EXPECT_EQ(a[static_cast<std::size_t>(k)].shift_px, 0);
  }
  o.jobs = 2;
  const std::vector<SearchRun> b = runSearchRobustness(o, params);
  EXPECT_EQ(searchRunsCsv(a), searchRunsCsv(b));
  EXPECT_EQ(searchTable(summarizeSearch(o, a)), searchTable(summarizeSearch(o, b)));
  const std::vector<SearchSetting> t = summarizeSearch(o, a);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t[0].success_rate, 1.0);
  // Noise changes the image: some run of the noisy settings differs from the clean one.
  bool differs = false;
  for (std::size_t i = 6; i < a.size(); ++i) differs = differs || a[i].shift_px != 0 || !a[i].success;
  EXPECT_TRUE(differs);
  o.blur_px = {-1};
  EXPECT_NE(o.validate().find("--blur"), std::string::npos);
}

}  // namespace

TEST(SweepStats, CountsAndQuantilesHaveKnownAnswers) {
  EXPECT_EQ(gw::sweep_stats::countsText({}), "");
  EXPECT_EQ(gw::sweep_stats::countsText({{"stale", 2}, {"converged", 7}}), "converged=7;stale=2");
  EXPECT_DOUBLE_EQ(gw::sweep_stats::quantile({4, 1, NAN, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(gw::sweep_stats::quantile({1, 2, 3, 4, 5}, 0.9), 4.6);
  EXPECT_TRUE(std::isnan(gw::sweep_stats::quantile({NAN}, 0.5)));
}
