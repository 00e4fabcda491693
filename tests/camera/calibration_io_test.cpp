// Calibration files: JSON and YAML/XML round trips, OpenCV-style files, malformed files.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

StereoCalibration sample() {
  StereoCalibration s = StereoCalibration::symmetric(
      CameraIntrinsics::fromCameraMatrix(cv::Matx33d(810, 0, 322, 0, 805, 238, 0, 0, 1), {640, 480}), 0.11,
      0.09);
  s.right = CameraIntrinsics::fromCameraMatrix(cv::Matx33d(790, 0, 318, 0, 800, 242, 0, 0, 1), {640, 480});
  s.right_mount.alpha_rad = 0.01;
  return s;
}

void expectSame(const StereoCalibration& a, const StereoCalibration& b) {
  for (CameraSide side : {CameraSide::Left, CameraSide::Right}) {
    SCOPED_TRACE(toString(side));
    EXPECT_NEAR(a.camera(side).fx_px(), b.camera(side).fx_px(), 1e-6);
    EXPECT_NEAR(a.camera(side).fy_px(), b.camera(side).fy_px(), 1e-6);
    EXPECT_NEAR(a.camera(side).u0_px, b.camera(side).u0_px, 1e-9);
    EXPECT_NEAR(a.camera(side).v0_px, b.camera(side).v0_px, 1e-9);
    EXPECT_EQ(a.camera(side).width_px, b.camera(side).width_px);
    EXPECT_EQ(a.camera(side).height_px, b.camera(side).height_px);
    EXPECT_TRUE(a.mount(side).cMe().isApprox(b.mount(side).cMe(), 1e-9));
  }
  EXPECT_NEAR(a.baseline_m, b.baseline_m, 1e-12);
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string errorOf(const std::string& path) {
  try {
    loadCalibration(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class CalibrationRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(CalibrationRoundTrip, SaveLoad) {
  const std::string path = test::tempDir() + "/calib" + GetParam();
  SCOPED_TRACE(path);
  saveCalibration(sample(), path);
  expectSame(loadCalibration(path), sample());
}

INSTANTIATE_TEST_SUITE_P(Formats, CalibrationRoundTrip, ::testing::Values(".json", ".yml", ".yaml", ".xml"));

TEST(CalibrationFile, JsonIsVersionedAndDocumented) {
  const nlohmann::json j = calibrationToJson(sample());
  EXPECT_EQ(j["format"], "gw-stereo-calibration");
  EXPECT_EQ(j["version"], 1);
  EXPECT_TRUE(j["left"]["intrinsics"].contains("f_m"));
  EXPECT_TRUE(j["right"]["mount"].contains("alpha_rad"));
}

TEST(CalibrationFile, JsonWithCameraMatrixAndDefaults) {
  const std::string path = test::tempDir() + "/k.json";
  writeText(path, R"({"baseline_m": 0.1, "setback_m": 0.05,
    "left": {"camera_matrix": [[800,0,320],[0,800,240],[0,0,1]], "width_px": 640, "height_px": 480}})");
  const StereoCalibration c = loadCalibration(path);
  EXPECT_NEAR(c.left.fx_px(), 800, 1e-9);
  EXPECT_NEAR(c.right.fx_px(), 800, 1e-9);
  EXPECT_NEAR(c.mountBaseline_m(), 0.1, 1e-12);
  EXPECT_NEAR(c.rMl().translation().x(), -0.1, 1e-12);
}

TEST(CalibrationFile, LandmarkSectionIsLeftToTheTargetGenerator) {
  const std::string path = test::tempDir() + "/lm.json";
  nlohmann::json j = calibrationToJson(sample());
  j["landmark"] = {{"border", "bottom"}};
  j["description"] = "head of the lab robot";
  writeText(path, j.dump());
  expectSame(loadCalibration(path), sample());
}

TEST(CalibrationFile, OpenCvStyleYaml) {
  const std::string path = test::tempDir() + "/opencv.yml";
  writeText(path, R"(%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 700., 0., 320., 0., 700., 240., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0.1, 0., 0., 0., 0. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.12, 0., 0. ]
)");
  const CalibrationFile f = readCalibrationFile(path);
  EXPECT_NEAR(f.calibration.left.fx_px(), 700, 1e-9);
  EXPECT_NEAR(f.calibration.right.v0_px, 240, 1e-9);
  EXPECT_NEAR(f.calibration.baseline_m, 0.12, 1e-12);
  ASSERT_EQ(f.warnings.size(), 2u);  // baseline from T, distortion ignored
  EXPECT_NE(f.warnings[1].find("distortion_coefficients"), std::string::npos);
}

struct BadFile {
  const char* name;
  const char* content;
  const char* expected;  // substring of the message
};

void PrintTo(const BadFile& c, std::ostream* os) { *os << c.name; }

class MalformedCalibration : public ::testing::TestWithParam<BadFile> {};

TEST_P(MalformedCalibration, IsRefusedNamingFileAndField) {
  const BadFile b = GetParam();
  const std::string path = test::tempDir() + "/" + b.name;
  writeText(path, b.content);
  const std::string msg = errorOf(path);
  SCOPED_TRACE(msg);
  EXPECT_NE(msg.find(path), std::string::npos);
  EXPECT_NE(msg.find(b.expected), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedCalibration,
    ::testing::Values(
        BadFile{"syntax.json", "{ \"baseline_m\": ", "parse"},
        BadFile{"nobaseline.json",
                R"({"left": {"camera_matrix": [[1,0,0],[0,1,0],[0,0,1]], "width_px": 4, "height_px": 4}})",
                "baseline_m: missing"},
        BadFile{"negbaseline.json", R"({"baseline_m": -1, "left": {}})", "baseline_m: must be in"},
        BadFile{"version.json", R"({"version": 7, "baseline_m": 0.1, "left": {}})",
                "version: unsupported version 7"},
        BadFile{"typo.json", R"({"baselin_m": 0.1})", "baselin_m: unknown field"},
        BadFile{"nointr.json", R"({"baseline_m": 0.1, "left": {}})", "left.intrinsics: missing"},
        BadFile{
            "badf.json",
            R"({"baseline_m": 0.1, "left": {"intrinsics": {"u0_px": 1, "v0_px": 1, "f_m": 0, "du_m": 1e-5, "dv_m": 1e-5, "width_px": 4, "height_px": 4}}})",
            "left.intrinsics.f_m: must be in"},
        BadFile{
            "badk.json",
            R"({"baseline_m": 0.1, "left": {"camera_matrix": [[1,0],[0,1]], "width_px": 4, "height_px": 4}})",
            "left.camera_matrix"},
        BadFile{
            "skew.json",
            R"({"baseline_m": 0.1, "left": {"camera_matrix": [[500,2,0],[0,500,0],[0,0,1]], "width_px": 4, "height_px": 4}})",
            "skew"},
        BadFile{"nosize.yml", "%YAML:1.0\n---\nbaseline_m: 0.1\n", "image_width"},
        BadFile{"nok.yml", "%YAML:1.0\n---\nimage_width: 4\nimage_height: 4\nbaseline_m: 0.1\n",
                "camera_matrix"},
        BadFile{"garbage.yml", "%YAML:1.0\n---\n: : [ {\n", "calibration file"},
        BadFile{"calib.txt", "whatever", "unsupported calibration file extension"}),
    [](const auto& info) { return test::testName(info.param.name); });

TEST(CalibrationFile, MissingFile) {
  EXPECT_NE(errorOf("/nonexistent/calib.json").find("does not exist"), std::string::npos);
}

}  // namespace
}  // namespace gw
