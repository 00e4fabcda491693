// grasp-cli search: runs the real binary (GW_CLI_PATH) on images drawn by the
// test and checks the JSON keys of docs/cli.md, exit codes and messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

using gw::test::slurp;

gw::test::ProgramRun cli(const std::vector<std::string>& args) {
  return gw::test::runProgram(GW_CLI_PATH, args);
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

class SearchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = gw::test::tempDir();
    rect_ = dir_ + "/rect.png";
    cv::imwrite(rect_,
                gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30));
  }
  std::string dir_, rect_;
};

TEST_F(SearchCli, ColourImagesReportTheWallsSearch) {
  cv::Mat1b gray = gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30);
  cv::Mat1b noise(gray.size());
  cv::randn(noise, 0, 2);  // a floor with some texture, so edges can be compared with it
  cv::Mat3b colour;
  cv::cvtColor(gray + noise, colour, cv::COLOR_GRAY2BGR);
  const std::string path = dir_ + "/colour.png";
  cv::imwrite(path, colour);
  auto r = cli({"search", path, "--json", dir_ + "/c.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(slurp(dir_ + "/c.json"));
  ASSERT_TRUE(j["segmentation"].contains("walls")) << j["segmentation"].dump();
  const auto& w = j["segmentation"]["walls"];
  EXPECT_EQ(w["applied"], false);  // a flat rectangle: no base edge beyond its outline
  for (const char* k : {"offset_px", "convergence", "evidence_ratio", "sharpness", "added_px", "message"})
    EXPECT_TRUE(w.contains(k)) << k;
  EXPECT_EQ(w["message"].get<std::string>().rfind("walls: none", 0), 0u) << w["message"];
  r = cli({"search", path, "--param", "object_walls=off", "--json", dir_ + "/off.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir_ + "/off.json"))["segmentation"].contains("walls"));
  r = cli({"search", rect_, "--json", dir_ + "/gray.json"});  // auto: gray images are not searched
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(slurp(dir_ + "/gray.json"))["segmentation"].contains("walls"));
}

TEST_F(SearchCli, JsonHasTheDocumentedKeys) {
  const auto r = cli({"search", rect_, "--json", dir_ + "/out.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir_ + "/out.json"));
  EXPECT_EQ(j["image"]["width"], 320);
  EXPECT_EQ(j["image"]["height"], 240);
  for (const char* k : {"value", "method", "bimodal"}) EXPECT_TRUE(j["threshold"].contains(k)) << k;
  for (const char* k : {"method", "reason", "polarity", "competing_objects", "perception_message"})
    EXPECT_TRUE(j["segmentation"].contains(k)) << k;
  EXPECT_NE(j["segmentation"]["perception_message"].get<std::string>().find("selected #0"),
            std::string::npos);
  for (const char* k : {"gap", "torque", "jaw", "range", "ends"})
    EXPECT_TRUE(j["grasps"][0]["quality_terms"].contains(k)) << k;
  EXPECT_EQ(j["objects"], 1);
  const auto& so = j["selected_object"];
  EXPECT_NEAR(so["area"].get<double>(), 150.0 * 60.0, 400.0);
  EXPECT_NEAR(so["centroid"][0].get<double>(), 160, 1.0);
  EXPECT_NEAR(so["centroid"][1].get<double>(), 120, 1.0);
  ASSERT_GE(so["contours"].size(), 1u);
  EXPECT_EQ(so["contours"][0]["external"], true);
  EXPECT_GT(so["contours"][0]["points"].get<int>(), 300);
  ASSERT_GE(j["grasps"].size(), 1u);
  const auto& g = j["grasps"][0];
  for (const char* k : {"p1", "p2", "type", "alpha", "beta", "gamma", "quality", "failed_criteria",
                        "location", "rrp", "relative"})
    EXPECT_TRUE(g.contains(k)) << k;
  EXPECT_EQ(g["type"], "squeezing");
  EXPECT_EQ(g["alpha"].size(), 2u);
  EXPECT_EQ(g["beta"].size(), 2u);
  EXPECT_LT(g["gamma"].get<double>(), 2.0);
  EXPECT_NEAR(g["opening"].get<double>(), 60, 2.5);
  EXPECT_EQ(g["failed_criteria"], 0);
  for (const char* k : {"dist_c", "angle_w_imin_deg", "dist_gp1", "dist_gp2"})
    EXPECT_TRUE(g["relative"].contains(k)) << k;
  EXPECT_TRUE(g["rrp"]["p1"].contains("interp"));
  EXPECT_TRUE(g["location"]["p2"].contains("point"));
  EXPECT_EQ(j["selected"], 0);
  EXPECT_EQ(j["status"], "ok");
}

TEST_F(SearchCli, JsonToStdoutAndStatusWithoutObject) {
  const std::string black = dir_ + "/black.png";
  cv::imwrite(black, cv::Mat1b(100, 80, static_cast<uchar>(0)));
  const auto r = cli({"search", black, "--json", "-"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_object");
  EXPECT_TRUE(j["selected"].is_null());
  EXPECT_TRUE(j["grasps"].empty());
}

TEST_F(SearchCli, UnusableInputExitsWith2AndOneLineNamingTheFile) {
  const std::string empty = dir_ + "/empty.png", junk = dir_ + "/junk.png", cut = dir_ + "/cut.png",
                    missing = dir_ + "/nope.png", no_images = dir_ + "/no_images";
  std::filesystem::create_directories(no_images);  // a folder is a batch: one without images is an error
  std::ofstream(empty).close();
  std::ofstream(junk) << "this is not an image at all";
  const std::string bytes = slurp(rect_);
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  for (const auto& f : {missing, empty, junk, cut, no_images}) {
    SCOPED_TRACE(f);
    const auto r = cli({"search", f});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  }
}

TEST_F(SearchCli, BadOptionsExitWith2) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"search", rect_, "--bogus", "1"},
                                             {"search", rect_, "--alpha", "abc"},
                                             {"search", rect_, "--alpha", "500"},
                                             {"search", rect_, "--param", "no_such_param=1"},
                                             {"search", rect_, "--param", "alpha_deg"},
                                             {"search", rect_, "--curvature", "k_banana"},
                                             {"search", rect_, "--repeat", "0"},
                                             {"search"}}) {  // (several images: a batch, search_cli)
    const auto r = cli(args);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_FALSE(r.err.empty());
  }
  const std::string bad_json = dir_ + "/bad.json", unknown = dir_ + "/unknown.json";
  std::ofstream(bad_json) << "{ \"alpha_deg\": ";
  std::ofstream(unknown) << "{ \"alpha_degrees\": 150 }";
  for (const auto& f : {bad_json, unknown}) {
    const auto r = cli({"search", rect_, "--params", f});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(f), std::string::npos) << r.err;
  }
}

TEST_F(SearchCli, EveryParameterIsSettableByNameAndAlias) {
  gw::ParameterSet set(gw::PerceptionParams::specs());
  set.add(gw::GraspParams::specs());
  std::vector<std::string> args = {"search", rect_, "--json", dir_ + "/p.json"};
  for (const auto& s : set.specs()) {
    args.push_back("--param");
    args.push_back(s.name + "=" + gw::toString(s.default_value));
  }
  args.insert(args.end(), {"--alpha", "150", "--beta", "12", "--gamma", "30", "--finger-width", "11"});
  auto r = cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(slurp(dir_ + "/p.json"));
  EXPECT_EQ(j["parameters"]["alpha_deg"], 150.0);
  EXPECT_EQ(j["parameters"]["beta_deg"], 12.0);
  EXPECT_EQ(j["parameters"]["gamma_px"], 30.0);
  EXPECT_EQ(j["parameters"]["finger_width_px"], 11.0);
  // --params file, then the command line wins.
  const std::string pf = dir_ + "/params.json";
  std::ofstream(pf) << "{ \"alpha_deg\": 140, \"beta_deg\": 8 }";
  r = cli({"search", rect_, "--params", pf, "--beta", "9", "--json", dir_ + "/q.json"});
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(slurp(dir_ + "/q.json"));
  EXPECT_EQ(j["parameters"]["alpha_deg"], 140.0);
  EXPECT_EQ(j["parameters"]["beta_deg"], 9.0);
}

TEST_F(SearchCli, OverlayAndRepeat) {
  const std::string ov = dir_ + "/ov.png";
  const auto r = cli({"search", rect_, "--overlay", ov, "--repeat", "3"});
  ASSERT_EQ(r.code, 0) << r.err;
  const cv::Mat img = cv::imread(ov);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 320);
  EXPECT_EQ(img.rows, 240);
  EXPECT_EQ(img.channels(), 3);
  // Something red was drawn (the selected grasp).
  cv::Mat red;
  cv::inRange(img, cv::Scalar(0, 0, 200), cv::Scalar(60, 60, 255), red);
  EXPECT_GT(cv::countNonZero(red), 20);
  double us = -1;
  ASSERT_EQ(std::sscanf(r.err.c_str(), "median_us: %lf", &us), 1) << r.err;
  EXPECT_GT(us, 0);
}

TEST_F(SearchCli, MaskIsTheSegmentationAndIsRefusedInABatch) {
  const std::string mask = dir_ + "/mask.png";
  const auto r = cli({"search", rect_, "--mask", mask});
  ASSERT_EQ(r.code, 0) << r.err;
  const cv::Mat m = cv::imread(mask, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(m.empty());
  ASSERT_EQ(m.type(), CV_8UC1);
  EXPECT_EQ(m.size(), cv::Size(320, 240));
  // The bright 150 x 60 rectangle is the object: 255 inside, 0 far outside.
  EXPECT_EQ(m.at<uchar>(120, 160), 255);
  EXPECT_EQ(m.at<uchar>(5, 5), 0);
  EXPECT_NEAR(cv::countNonZero(m), 150 * 60, 0.03 * 150 * 60);
  const auto b = cli({"search", rect_, rect_, "--mask", mask});
  EXPECT_NE(b.code, 0);
  EXPECT_NE(b.err.find("--mask takes one IMAGE"), std::string::npos) << b.err;
}

TEST_F(SearchCli, SampleImagesAreProcessed) {
  const std::string samples = gw::test::sourceDir() + "/samples/images";
  if (!std::filesystem::is_directory(samples)) GTEST_SKIP() << "no samples/images";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(samples)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".png" && ext != ".jpg") continue;
    const auto r = cli({"search", e.path().string(), "--json", dir_ + "/s.json"});
    EXPECT_EQ(r.code, 0) << e.path() << r.err;
    const auto j = nlohmann::json::parse(slurp(dir_ + "/s.json"));
    EXPECT_TRUE(j.contains("status"));
    ++n;
  }
  EXPECT_GT(n, 0);
}

}  // namespace
