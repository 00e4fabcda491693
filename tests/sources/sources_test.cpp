// Sequence sources read back what was written, and broken frames are errors of
// that frame only; openSource() dispatch; pose CSV; the stereo-head sensor.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "architecture/data_store.hpp"
#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "simulation/simulated_world.hpp"
#include "sources/image_sources.hpp"
#include "sources/open_source.hpp"
#include "sources/pose_csv.hpp"
#include "sources/stereo_head_sensor.hpp"
#include "support/test_support.hpp"

namespace fs = std::filesystem;

namespace gw {
namespace {

cv::Mat1b pattern(int k, cv::Size size = {64, 48}) {
  cv::Mat1b m(size, static_cast<uchar>(10 * k));
  cv::circle(m, {10 + k, 20}, 5, 255, cv::FILLED);
  return m;
}

std::string makeStereoFolder(int n) {
  const std::string dir = test::tempDir();
  fs::create_directories(dir + "/left");
  fs::create_directories(dir + "/right");
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/%06d.png", k);
    cv::imwrite(dir + "/left" + name, pattern(k));
    cv::imwrite(dir + "/right" + name, pattern(k + 1));
  }
  return dir;
}

TEST(ImageFiles, NaturalOrderAndFiltering) {
  const std::string dir = test::tempDir();
  for (const char* n : {"f10.png", "f2.png", "f1.PNG", "notes.txt", "f3.jpg"})
    std::ofstream(dir + "/" + n) << "x";
  const auto files = listImageFiles(dir);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(fs::path(files[0]).filename(), "f1.PNG");
  EXPECT_EQ(fs::path(files[1]).filename(), "f2.png");
  EXPECT_EQ(fs::path(files[2]).filename(), "f3.jpg");
  EXPECT_EQ(fs::path(files[3]).filename(), "f10.png");
}

TEST(StereoSequence, ReadsBackFramesInOrder) {
  const std::string dir = makeStereoFolder(4);
  StereoSequenceSource src(dir);
  EXPECT_EQ(src.frameCount(), 4);
  EXPECT_TRUE(src.isStereo());
  for (int k = 0; k < 4; ++k) {
    auto f = src.next();
    ASSERT_TRUE(f);
    EXPECT_TRUE(f->errors.empty());
    EXPECT_EQ(f->index, k);
    EXPECT_EQ(cv::norm(f->left, pattern(k), cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(f->right, pattern(k + 1), cv::NORM_INF), 0.0);
    EXPECT_NEAR(f->time_s, 0.04 * k, 1e-12);
  }
  EXPECT_FALSE(src.next());
  auto f2 = src.frame(2);
  ASSERT_TRUE(f2);
  EXPECT_EQ(cv::norm(f2->left, pattern(2), cv::NORM_INF), 0.0);
  src.rewind();
  EXPECT_EQ(src.next()->index, 0);
  EXPECT_FALSE(src.calibration());
}

TEST(StereoSequence, BrokenFramesAreReportedAndTheSequenceGoesOn) {
  const std::string dir = makeStereoFolder(5);
  fs::remove(dir + "/right/000001.png");                         // missing right
  std::ofstream(dir + "/left/000002.png") << "not a png";        // unreadable left
  cv::imwrite(dir + "/right/000003.png", pattern(3, {32, 24}));  // size mismatch
  StereoSequenceSource src(dir);
  ASSERT_EQ(src.frameCount(), 5);
  std::vector<StereoFrame> frames;
  while (auto f = src.next()) frames.push_back(*f);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_TRUE(frames[0].errors.empty());
  ASSERT_EQ(frames[1].errors.size(), 1u);
  EXPECT_NE(frames[1].errors[0].find("right image missing"), std::string::npos);
  EXPECT_TRUE(frames[1].usable());
  EXPECT_FALSE(frames[1].stereo());
  ASSERT_EQ(frames[2].errors.size(), 1u);
  EXPECT_NE(frames[2].errors[0].find("cannot read left image"), std::string::npos);
  EXPECT_NE(frames[2].errors[0].find("000002.png"), std::string::npos);
  EXPECT_FALSE(frames[2].usable());
  ASSERT_EQ(frames[3].errors.size(), 1u);
  EXPECT_NE(frames[3].errors[0].find("sizes differ"), std::string::npos);
  EXPECT_TRUE(frames[3].usable());
  EXPECT_TRUE(frames[4].errors.empty());
  EXPECT_TRUE(frames[4].stereo());
}

TEST(StereoSequence, LeftMissingAndPositionalPairing) {
  const std::string dir = makeStereoFolder(3);
  fs::remove(dir + "/left/000000.png");
  StereoSequenceSource src(dir);
  auto f = src.next();
  ASSERT_TRUE(f);
  EXPECT_FALSE(f->usable());
  EXPECT_NE(f->errors.at(0).find("left image missing"), std::string::npos);

  // Different names on each side: paired by position.
  const std::string d2 = test::tempDir();
  fs::create_directories(d2 + "/left");
  fs::create_directories(d2 + "/right");
  cv::imwrite(d2 + "/left/L_1.png", pattern(1));
  cv::imwrite(d2 + "/left/L_2.png", pattern(2));
  cv::imwrite(d2 + "/right/R_1.png", pattern(3));
  cv::imwrite(d2 + "/right/R_2.png", pattern(4));
  StereoSequenceSource s2(d2);
  ASSERT_EQ(s2.frameCount(), 2);
  auto g = s2.frame(1);
  EXPECT_TRUE(g->errors.empty());
  EXPECT_EQ(cv::norm(g->right, pattern(4), cv::NORM_INF), 0.0);
}

TEST(StereoSequence, MissingFolderIsAnInputError) {
  EXPECT_THROW(StereoSequenceSource("/nonexistent/folder"), InputError);
  const std::string dir = test::tempDir();
  fs::create_directories(dir + "/left");
  EXPECT_THROW(StereoSequenceSource src(dir), InputError);  // no images
}

TEST(StereoSequence, SideFilesGivePosesAndCalibration) {
  const std::string dir = makeStereoFolder(3);
  std::vector<PoseRecord> poses;
  for (int k = 0; k < 3; ++k) poses.push_back({k, 0.1 * k, poseXyzYaw(0.01 * k, 0, 0, 0.1 * k)});
  writePoseCsv(dir + "/poses.csv", poses);
  saveCalibration(StereoCalibration::symmetric(CameraIntrinsics::ideal({64, 48}, 80), 0.1, 0.05),
                  dir + "/calibration.json");
  StereoSequenceSource src(dir);
  ASSERT_TRUE(src.calibration());
  EXPECT_NEAR(src.calibration()->left.fx_px(), 80, 1e-9);
  auto f = src.frame(2);
  ASSERT_TRUE(f->wMe_truth);
  EXPECT_TRUE(f->wMe_truth->isApprox(poses[2].wMe, 1e-12));
  EXPECT_NEAR(f->time_s, 0.2, 1e-12);
}

TEST(PoseCsv, RoundTripAndMalformed) {
  const std::string dir = test::tempDir();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  writePoseCsv(dir + "/p.csv", {{0, 0.0, Eigen::Isometry3d::Identity()}, {1, 0.04, T}});
  const auto r = readPoseCsv(dir + "/p.csv");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(r[1].wMe.isApprox(T, 1e-14));
  EXPECT_EQ(r[1].frame, 1);
  std::ofstream(dir + "/bad.csv") << poseCsvHeader() << "\n0,0,1,2,x,1,0,0,0,0\n";
  try {
    readPoseCsv(dir + "/bad.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/nohdr.csv") << "a,b\n";
  EXPECT_THROW(readPoseCsv(dir + "/nohdr.csv"), InputError);
}

TEST(MonoSequence, ReadsAFolderAndReportsBadFiles) {
  const std::string dir = test::tempDir();
  cv::imwrite(dir + "/a1.png", pattern(1));
  std::ofstream(dir + "/a2.png") << "garbage";
  cv::Mat color(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::imwrite(dir + "/a3.png", color);
  MonoSequenceSource src(dir);
  ASSERT_EQ(src.frameCount(), 3);
  EXPECT_FALSE(src.isStereo());
  auto f1 = src.next(), f2 = src.next(), f3 = src.next();
  EXPECT_TRUE(f1->errors.empty());
  EXPECT_FALSE(f2->usable());
  EXPECT_FALSE(f2->errors.empty());
  ASSERT_TRUE(f3->usable());
  EXPECT_EQ(f3->left.type(), CV_8UC1);
  EXPECT_FALSE(src.next());
}

TEST(MonoSequence, ColourFilesAlsoGiveTheirBgrImage) {
  const std::string dir = test::tempDir() + "/mono_colour";
  fs::create_directories(dir);
  cv::imwrite(dir + "/f0.png", cv::Mat3b(24, 32, cv::Vec3b(200, 30, 60)));
  cv::imwrite(dir + "/f1.png", pattern(1));  // gray
  MonoSequenceSource src(dir);
  const auto f0 = src.next(), f1 = src.next();
  ASSERT_TRUE(f0 && f0->usable() && f1 && f1->usable());
  EXPECT_EQ(f0->left.type(), CV_8UC1);
  ASSERT_EQ(f0->left_colour.type(), CV_8UC3);
  EXPECT_EQ(f0->left_colour.at<cv::Vec3b>(5, 5), cv::Vec3b(200, 30, 60));
  EXPECT_TRUE(f1->left_colour.empty());
  EXPECT_EQ(cv::norm(f1->left, pattern(1), cv::NORM_INF), 0.0) << "a gray file's pixels as written";
}

TEST(SingleImage, OneFrame) {
  const std::string dir = test::tempDir();
  cv::imwrite(dir + "/x.png", pattern(2));
  SingleImageSource s(dir + "/x.png");
  EXPECT_TRUE(s.next());
  EXPECT_FALSE(s.next());
  s.rewind();
  EXPECT_TRUE(s.next());
  EXPECT_THROW(SingleImageSource(dir + "/missing.png"), InputError);
  s.rewind();
  EXPECT_TRUE(s.next()->left_colour.empty()) << "a gray file has no colour image";
}

TEST(SingleImage, AColourFileAlsoGivesItsBgrImage) {
  const std::string dir = test::tempDir();
  cv::Mat3b bgr(48, 64, cv::Vec3b(10, 120, 230));
  cv::Mat4b bgra(48, 64, cv::Vec4b(10, 120, 230, 255));
  cv::imwrite(dir + "/c.png", bgr);
  cv::imwrite(dir + "/ca.png", bgra);
  for (const char* name : {"/c.png", "/ca.png"}) {
    SCOPED_TRACE(name);
    SingleImageSource s(dir + name);
    const auto f = s.next();
    ASSERT_TRUE(f && f->usable());
    EXPECT_EQ(f->left.type(), CV_8UC1);
    ASSERT_EQ(f->left_colour.type(), CV_8UC3);
    EXPECT_EQ(f->left_colour.at<cv::Vec3b>(20, 30), cv::Vec3b(10, 120, 230));
  }
}

TEST(VideoFile, ReadsFramesWhenACodecIsAvailable) {
  const std::string path = test::tempDir() + "/v.avi";
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {64, 48}, false);
  if (!w.isOpened()) GTEST_SKIP() << "no MJPG writer in this OpenCV build";
  for (int k = 0; k < 5; ++k) w.write(pattern(k));
  w.release();
  VideoFileSource v(path);
  int n = 0;
  while (auto f = v.next()) {
    EXPECT_TRUE(f->usable());
    EXPECT_EQ(f->left.type(), CV_8UC1);
    ++n;
  }
  EXPECT_EQ(n, 5);
  v.rewind();
  EXPECT_TRUE(v.next());
  EXPECT_THROW(VideoFileSource(test::tempDir() + "/none.avi"), InputError);
}

TEST(OpenSource, DispatchesOnTheSpec) {
  const std::string stereo = makeStereoFolder(2);
  EXPECT_EQ(classifySource(stereo), SourceKind::StereoFolder);
  EXPECT_EQ(classifySource(stereo + "/left"), SourceKind::MonoFolder);
  EXPECT_EQ(classifySource(stereo + "/left/000000.png"), SourceKind::Image);
  EXPECT_EQ(classifySource("camera:0"), SourceKind::Camera);
  EXPECT_EQ(classifySource("builtin"), SourceKind::Scene);
  const std::string scene = test::sourceDir() + "/samples/scenes/default.json";
  EXPECT_EQ(classifySource(scene), SourceKind::Scene);
  auto s = openSource(scene);
  EXPECT_TRUE(s->isStereo());
  EXPECT_TRUE(s->calibration());
  EXPECT_TRUE(openSource(stereo)->isStereo());
  EXPECT_FALSE(openSource(stereo + "/left")->isStereo());
  EXPECT_EQ(openSource(stereo + "/left/000000.png")->frameCount(), 1);
  EXPECT_TRUE(openSource("builtin")->next()->stereo());
  EXPECT_THROW(openSource("/nonexistent/x.json"), InputError);
  EXPECT_THROW(openSource("camera:abc"), InputError);
  EXPECT_THROW(openSource("camera:97"), InputError);  // no such device
  const std::string txt = test::tempDir() + "/x.txt";
  std::ofstream(txt) << "x";
  EXPECT_THROW(openSource(txt), InputError);
  // A calibration JSON is not a scene.
  const std::string calib = test::tempDir() + "/c.json";
  saveCalibration(StereoCalibration{}, calib);
  try {
    openSource(calib);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a scene"), std::string::npos) << e.what();
  }
}

TEST(StereoHeadSensor, WritesFramesAndCalibration) {
  SimulatedWorld world(builtinScene());
  StereoHeadSensor sensor(world);
  DataStore store;
  Ports ports(store, {}, {{"frame", "head/frame"}, {"calibration", "head/calib"}});
  sensor.process(ports);
  auto f = store.get<StereoFrame>("head/frame");
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->stereo());
  EXPECT_TRUE(store.get<StereoCalibration>("head/calib"));
  const std::string dir = makeStereoFolder(1);
  StereoSequenceSource seq(dir);
  StereoHeadSensor s2(seq);
  Ports p2(store, {}, {{"frame", "seq/frame"}});  // calibration not bound: fine
  s2.process(p2);
  EXPECT_FALSE(s2.finished());
  s2.process(p2);
  EXPECT_TRUE(s2.finished());
  s2.reset();
  EXPECT_FALSE(s2.finished());
}

}  // namespace
}  // namespace gw
