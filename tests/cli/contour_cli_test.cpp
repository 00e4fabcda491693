// grasp-cli polyapprox and bspline: JSON fields on a points file and an image,
// reproducible GA for a seed, bad input (malformed points file) exits with 2
// and names the file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

int contourCli(const std::string& args, std::string* err = nullptr) {
  const gw::test::ProgramRun r = gw::test::runProgram(GW_CLI_PATH, args);
  if (err) *err = r.err;
  return r.code;
}

std::string squareFile() {  // a 40 x 40 px square sampled every px, corners at 0, 40, 80, 120
  const std::string path = gw::test::tempDir() + "/square.txt";
  std::ofstream out(path);
  for (int i = 0; i < 40; ++i) out << 10 + i << " 10\n";
  for (int i = 0; i < 40; ++i) out << "50 " << 10 + i << "\n";
  for (int i = 0; i < 40; ++i) out << 50 - i << " 50\n";
  for (int i = 0; i < 40; ++i) out << "10 " << 50 - i << "\n";
  return path;
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(PolyapproxCli, EveryMethodFindsTheSquaresCorners) {
  const std::string pts = squareFile();
  for (const char* method : {"ga --init seed", "optimal", "dp"}) {
    SCOPED_TRACE(method);
    const std::string out = gw::test::tempDir() + "/poly.json";
    ASSERT_EQ(
        contourCli("polyapprox " + pts + " --method " + std::string(method) + " --vertices 4 --json " + out),
        0);
    const auto j = readJson(out);
    EXPECT_EQ(j["n_d"], 4);
    EXPECT_EQ(j["vertices"], nlohmann::json::array({0, 40, 80, 120}));
    EXPECT_NEAR(j["e2_px2"].get<double>(), 0.0, 1e-9);
    for (const char* k : {"einf_px", "eo", "time_ms", "n_points"}) EXPECT_TRUE(j.contains(k)) << k;
  }
}

TEST(PolyapproxCli, GaIsReproducibleForASeedAndReportsItsFitness) {
  const std::string pts = squareFile(), a = gw::test::tempDir() + "/a.json",
                    b = gw::test::tempDir() + "/b.json";
  const std::string args =
      "polyapprox " + pts + " --method ga --population 60 --generations 50 --seed 7 --json ";
  ASSERT_EQ(contourCli(args + a), 0);
  ASSERT_EQ(contourCli(args + b + " --threads 2"), 0);
  const auto ja = readJson(a), jb = readJson(b);
  EXPECT_EQ(ja["vertices"], jb["vertices"]);
  EXPECT_EQ(ja["generations"], 50);
  EXPECT_EQ(ja["fitness"].size(), 51u);
  EXPECT_EQ(ja["fitness"], jb["fitness"]);
}

TEST(PolyapproxCli, WorksOnAnImage) {
  const std::string img = gw::test::tempDir() + "/square.png";
  cv::imwrite(img, gw::test::drawPolygon({200, 160}, {{40, 30}, {150, 30}, {150, 120}, {40, 120}}));
  const std::string out = gw::test::tempDir() + "/img.json";
  ASSERT_EQ(contourCli("polyapprox " + img + " --method dp --max-error 1.5 --json " + out), 0);
  const auto j = readJson(out);
  EXPECT_GE(j["n_d"].get<int>(), 4);
  EXPECT_LE(j["einf_px"].get<double>(), 1.5 + 1e-9);
}

TEST(PolyapproxCli, BadInputExitsWithTwoNamingFileAndLine) {
  const std::string bad = gw::test::tempDir() + "/bad.txt";
  std::ofstream(bad) << "1 2\n3 4\nfive 6\n7 8\n";
  std::string err;
  EXPECT_EQ(contourCli("polyapprox " + bad + " --method dp", &err), 2);
  EXPECT_NE(err.find(bad), std::string::npos) << err;
  EXPECT_NE(err.find("line 3"), std::string::npos) << err;
  const std::string pts = squareFile();
  EXPECT_EQ(contourCli("polyapprox " + pts + " --method fast"), 2);
  EXPECT_EQ(contourCli("polyapprox " + pts + " --vertices 4 --max-error 2"), 2);
  EXPECT_EQ(contourCli("polyapprox " + pts + " --method optimal --vertices 500"), 2);
  EXPECT_EQ(contourCli("polyapprox " + pts + " --error l1"), 2);
  EXPECT_EQ(contourCli("polyapprox /nonexistent.txt"), 2);
  EXPECT_EQ(contourCli("polyapprox"), 2);
  std::string range;  // the parameter table validates the GA's parameters
  EXPECT_EQ(contourCli("polyapprox " + pts + " --ga_population 1", &range), 2);
  EXPECT_NE(range.find("ga_population"), std::string::npos) << range;
  EXPECT_EQ(contourCli("polyapprox " + pts + " --population 1"), 2);  // the alias too
  EXPECT_EQ(contourCli("polyapprox " + pts + " --param ga_improvement=best"), 2);
  EXPECT_EQ(contourCli("polyapprox " + pts + " --setting fast"), 2);
}

TEST(PolyapproxCli, ThesisSettingIsThePlainGaAndParametersComeFromTheTable) {
  const std::string pts = squareFile(), out = gw::test::tempDir() + "/thesis.json";
  ASSERT_EQ(
      contourCli("polyapprox " + pts + " --setting thesis --ga_generations 20 --vertices 4 --json " + out),
      0);
  auto j = readJson(out);
  EXPECT_EQ(j["improvement"], "none");
  EXPECT_EQ(j["generations"], 20);
  ASSERT_EQ(contourCli("polyapprox " + pts + " --param ga_generations=15 --vertices 4 --json " + out), 0);
  j = readJson(out);
  EXPECT_EQ(j["improvement"], "repair_shift");
  EXPECT_EQ(j["generations"], 15);
  EXPECT_EQ(j["vertices"], nlohmann::json::array({0, 40, 80, 120}));
}

TEST(BSplineCli, FitsAContourWithinTheAccuracy) {
  const std::string path = gw::test::tempDir() + "/ellipse.txt";
  {
    std::ofstream out(path);
    for (int i = 0; i < 300; ++i) {
      const double t = 2 * M_PI * i / 300;
      out << 100 + 60 * std::cos(t) << " " << 100 + 35 * std::sin(t) << "\n";
    }
  }
  const std::string out = gw::test::tempDir() + "/spline.json";
  ASSERT_EQ(contourCli("bspline " + path + " --accuracy 1 --samples 50 --json " + out), 0);
  const auto j = readJson(out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LE(j["achieved_accuracy_px"].get<double>(), 1.0);
  EXPECT_GE(j["control_points"].size(), 4u);
  EXPECT_EQ(j["samples"].size(), 50u);
  std::string err;
  EXPECT_EQ(contourCli("bspline " + path + " --accuracy -1", &err), 2);
  const std::string bad = gw::test::tempDir() + "/bad.dat";
  std::ofstream(bad) << "1 2\n3\n";
  EXPECT_EQ(contourCli("bspline " + bad, &err), 2);
  EXPECT_NE(err.find("line 2"), std::string::npos) << err;
}

}  // namespace
