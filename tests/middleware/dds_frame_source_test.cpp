// DdsFrameSource: stamp pairing of two image topics (a lost partner drops its image, a
// repeated pair is not a new frame),
// colour converted to gray, the error frame after the timeout, openSource("dds:..."),
// and grasp-cli track reading grasp-robot's cameras from another process.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/dds_frame_source.hpp"
#include "middleware/port_codecs.hpp"
#include "sources/open_source.hpp"

namespace {

using namespace gw::dds;

TEST(DdsFrameSource, PairsEqualStampsAndDropsImagesWhosePartnerIsLost) {
  gw::test::useLoopbackDomain(gw::test::domain::kFrameSourcePairs);
  auto p = std::make_shared<Participant>(gw::test::domain::kFrameSourcePairs);
  DdsFrameSource src(p, "rt/cam/left", "rt/cam/right", 2.0);
  Writer l(*p, &sensor_msgs_msg_dds__Image__desc, "rt/cam/left", QosProfile::Commands);
  Writer r(*p, &sensor_msgs_msg_dds__Image__desc, "rt/cam/right", QosProfile::Commands);
  for (int i = 0; i < 500 && (l.matchedReaders() == 0 || r.matchedReaders() == 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto send = [](Writer& w, double t_s, const cv::Mat& img) {
    auto h = toMsg(img, t_s, "cam");
    w.write(&h.msg);
  };
  const cv::Mat gray(4, 6, CV_8UC1, cv::Scalar(9)), bgr(4, 6, CV_8UC3, cv::Scalar(30, 60, 90));
  send(l, 1.0, gray);
  send(l, 2.0, gray);
  send(l, 3.0, gray);
  send(r, 2.0, bgr);  // right 1.0 was lost
  send(r, 3.0, bgr);
  auto f = src.next();
  ASSERT_TRUE(f && f->usable()) << (f && !f->errors.empty() ? f->errors[0] : "");
  EXPECT_DOUBLE_EQ(f->time_s, 2.0);
  EXPECT_EQ(f->index, 0);
  EXPECT_EQ(f->right.type(), CV_8UC1);  // colour -> gray
  f = src.next();
  ASSERT_TRUE(f && f->usable());
  EXPECT_DOUBLE_EQ(f->time_s, 3.0);
  EXPECT_EQ(src.framesPaired(), 2);
  EXPECT_EQ(src.imagesDropped(), 1);
  send(l, 3.0, gray);  // the same pair again (a lockstep robot resends): not a new frame
  send(r, 3.0, bgr);
  src.setTimeout(0.2);
  f = src.next();  // nothing more: an error frame, not the end
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->usable());
  ASSERT_EQ(f->errors.size(), 1u);
  EXPECT_NE(f->errors[0].find("no stereo pair on rt/cam/left + rt/cam/right"), std::string::npos)
      << f->errors[0];
  EXPECT_EQ(src.pairsRepeated(), 1);
  EXPECT_EQ(src.framesPaired(), 2);
}

TEST(DdsFrameSource, OpenSourceKnowsTheDdsScheme) {
  gw::test::useLoopbackDomain(gw::test::domain::kFrameSourceScheme);
  registerDdsSource();
  EXPECT_EQ(gw::classifySource("dds:/left/image_raw,/right/image_raw"), gw::SourceKind::Remote);
  auto src = gw::openSource("dds:/left/image_raw,/right/image_raw");
  EXPECT_EQ(src->description().rfind("DDS images rt/left/image_raw + rt/right/image_raw (domain " +
                                         std::to_string(gw::test::domain::kFrameSourceScheme) +
                                         "; "
                                         "UNAUTHENTICATED link (no keystore given)",
                                     0),
            0u)
      << src->description();
  for (const char* bad : {"dds:/left/image_raw", "dds:/a,/b,/c", "dds:/a b,/c"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(gw::openSource(bad), gw::InputError);
  }
}

TEST(DdsFrameSource, GraspCliTracksTheStereoHeadOfGraspRobot) {
  gw::test::useLoopbackDomain(gw::test::domain::kFrameSourceTrack);
  const std::string dir = gw::test::tempDir();
  gw::test::ChildProcess robot({GW_ROBOT_PATH, gw::test::sourceDir() + "/samples/scenes/default.json"},
                               dir + "/robot.txt");
  gw::test::ChildProcess track(
      {GW_CLI_PATH, "track", "--source", "dds:/robot1/left/image_raw,/robot1/right/image_raw", "--stereo",
       "--frames", "5"},
      dir + "/track.txt");
  ASSERT_EQ(track.wait(60), 0) << track.output();
  const std::string out = track.output();
  EXPECT_NE(out.find("5 frames: new grasp 1; tracked 4;"), std::string::npos) << out;
  EXPECT_EQ(out.find("unusable"), std::string::npos) << out;
}

}  // namespace
