// The Session driven offscreen: a parameter edit while viewing a past frame
// re-runs THAT frame, batch runs report progress and can be cancelled, the
// landmark is an undoable edit that reaches the engine, folders open as sources.
#include <gtest/gtest.h>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "main_window.hpp"
#include "session.hpp"
#include "support/test_support.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::sceneDefault;
using gw::test::Workbench;

TEST(Session, ParameterChangeOnAPastFrameRerunsThatFrame) {
  Workbench b;
  b.open(sceneDefault());
  b.steps(5);
  ASSERT_EQ(b.frameIndex(), 5);
  const FramePtr latest = b.session.playback()->historyAt(5), f2 = b.session.playback()->historyAt(2);
  ASSERT_TRUE(f2->control_ran);
  b.session.playback()->stepBack();
  b.session.playback()->stepBack();
  b.session.playback()->stepBack();
  ASSERT_EQ(b.frameIndex(), 2);

  const double lambda = b.session.parameters().getDouble("lambda_per_s");
  ASSERT_TRUE(b.session.editParameter("lambda_per_s", ParamValue(lambda * 2)));
  ASSERT_TRUE(b.session.engine()->waitIdle());
  ASSERT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
  const FramePtr rerun = b.session.playback()->currentFrame();
  EXPECT_EQ(rerun->frame_index, 2);  // the frame on screen, not the latest
  EXPECT_TRUE(rerun->reprocessed);
  EXPECT_EQ(b.session.playback()->currentHistoryIndex(), 2);
  EXPECT_EQ(b.session.playback()->historySize(), 6);
  EXPECT_EQ(b.session.playback()->historyAt(5), latest);  // the live frame is untouched
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(rerun->control.velocity_unsaturated[i], 2 * f2->control.velocity_unsaturated[i], 1e-9) << i;
  EXPECT_FALSE(b.session.playback()->currentFrameStale());

  b.session.playback()->stepForward();  // frame 3 was computed with the old gain
  EXPECT_TRUE(b.session.playback()->currentFrameStale());
  EXPECT_TRUE(b.window.workbenchStatusBar()->text().contains("earlier parameters"))
      << b.window.workbenchStatusBar()->text().toStdString();
  b.session.playback()->reprocess();
  ASSERT_TRUE(b.session.engine()->waitIdle());
  EXPECT_EQ(b.frameIndex(), 3);
  EXPECT_FALSE(b.session.playback()->currentFrameStale());

  // Undo puts the old gain back; the live loop goes on from frame 5.
  b.session.undoStack()->undo();
  ASSERT_TRUE(b.session.engine()->waitIdle());
  EXPECT_DOUBLE_EQ(b.session.parameters().getDouble("lambda_per_s"), lambda);
  b.session.playback()->jumpToHistoryIndex(5);
  b.session.playback()->stepForward();
  ASSERT_TRUE(b.session.engine()->waitIdle());
  EXPECT_EQ(b.frameIndex(), 6);
}

TEST(Session, BatchRunReportsProgressAndEnds) {
  Workbench b;
  b.open(sceneDefault());
  QSignalSpy spy(b.session.playback(), &PlaybackController::progress);
  b.session.playback()->runBatch(20);
  ASSERT_TRUE(b.session.engine()->waitIdle(60000));
  EXPECT_EQ(b.frameIndex(), 20);
  ASSERT_GE(spy.count(), 3);
  EXPECT_EQ(spy.first().at(1).toInt(), 20);  // total announced first
  EXPECT_EQ(spy.last().at(1).toInt(), 0);    // then finished
  bool saw_half = false;
  for (const auto& args : spy) saw_half |= args.at(0).toInt() == 10 && args.at(1).toInt() == 20;
  EXPECT_TRUE(saw_half);
}

TEST(Session, BatchRunToTheEndCanBeCancelled) {
  Workbench b;
  b.open(sceneDefault());
  QSignalSpy spy(b.session.playback(), &PlaybackController::progress);
  b.session.playback()->runBatch(0);  // the simulated loop has no end but convergence: unknown length
  ASSERT_GE(spy.count(), 1);
  EXPECT_EQ(spy.first().at(1).toInt(), -1);
  // Let a few frames run, then cancel.
  QElapsedTimer waited;
  waited.start();
  while (b.frameIndex() < 5 && waited.elapsed() < 30000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  ASSERT_GE(b.frameIndex(), 5) << "the batch run did not start";
  b.session.playback()->cancelWork();
  ASSERT_TRUE(b.session.engine()->waitIdle(30000));
  const int stopped_at = b.frameIndex();
  EXPECT_LT(stopped_at, 60);  // the default scene converges after ~500 frames at the default gain
  EXPECT_EQ(spy.last().at(1).toInt(), 0);
  QCoreApplication::processEvents();
  EXPECT_EQ(b.frameIndex(), stopped_at);  // nothing more is processed
}

TEST(Session, LandmarkEditIsUndoableAndReachesTheEngine) {
  Workbench b;
  b.open(sceneDefault());
  b.steps(2);
  const FramePtr before = b.session.playback()->currentFrame();
  ASSERT_TRUE(before->target_ran && before->target.valid());
  const auto default_px = before->target.landmark_px;

  // A landmark 12 px lower in both images (same depth).
  nlohmann::json lm;
  lm["border"] = "bottom";
  lm["depth_m"] = {0.4, 0.4};
  const char* cam[2] = {"left", "right"};
  for (int c = 0; c < 2; ++c)
    lm[cam[c]] = {{"p1_px", {default_px[c][0].x, default_px[c][0].y + 12}},
                  {"p2_px", {default_px[c][1].x, default_px[c][1].y + 12}}};
  ASSERT_TRUE(b.session.editLandmark(lm, "test landmark"));
  ASSERT_TRUE(b.session.engine()->waitIdle());
  ASSERT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
  const FramePtr after = b.session.playback()->currentFrame();
  ASSERT_TRUE(after->target_ran);
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(after->target.landmark_px[c][i].y, default_px[c][i].y + 12, 1e-9);
  EXPECT_EQ(b.session.landmarkJson(), lm);

  b.session.undoStack()->undo();
  ASSERT_TRUE(b.session.engine()->waitIdle());
  EXPECT_TRUE(b.session.landmarkJson().is_null());
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(b.session.playback()->currentFrame()->target.landmark_px[c][i].y, default_px[c][i].y, 1e-9);

  nlohmann::json bad = lm;
  bad.erase("right");
  EXPECT_FALSE(b.session.editLandmark(bad, "bad"));
  EXPECT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.session.landmarkJson().is_null());  // kept
}

TEST(Session, OpensAStereoFolderAndSteps) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(test::tempDir()) / "stereo_seq";
  fs::remove_all(dir);
  fs::create_directories(dir / "left");
  fs::create_directories(dir / "right");
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%03d.png", i);
    cv::imwrite((dir / "left" / name).string(),
                test::drawPolygon({320, 240}, test::rotatedRect({160.0 + i, 120}, 140, 60, 20), 40, 210));
    cv::imwrite((dir / "right" / name).string(),
                test::drawPolygon({320, 240}, test::rotatedRect({140.0 + i, 120}, 140, 60, 20), 40, 210));
  }
  Workbench b;
  b.open(QString::fromStdString(dir.string()));
  ASSERT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
  EXPECT_EQ(b.session.source().kind, SourceSpec::Kind::Folder);
  EXPECT_TRUE(b.session.sourceStereo());
  EXPECT_EQ(b.session.sourceFrameCount(), 3);
  ASSERT_NE(b.session.playback()->currentFrame(), nullptr);
  EXPECT_FALSE(b.session.playback()->currentFrame()->right_gray.empty());
  EXPECT_EQ(b.session.playback()->currentFrame()->right_perception.status, PerceptionStatus::Ok);
  b.steps(2);
  EXPECT_EQ(b.frameIndex(), 2);
  b.session.playback()->stepForward();  // past the end: logged, nothing breaks
  ASSERT_TRUE(b.session.engine()->waitIdle());
  EXPECT_EQ(b.frameIndex(), 2);
}

TEST(Session, SessionFileBringsBackLandmarkFrameAndLayout) {
  const QString path = QString::fromStdString(test::tempDir() + "/landmark.gwsession");
  nlohmann::json lm;
  {
    Workbench b;
    b.open(sceneDefault());
    b.steps(4);
    const auto px = b.session.playback()->currentFrame()->target.landmark_px;
    lm["border"] = "bottom";
    lm["depth_m"] = {0.4, 0.4};
    const char* cam[2] = {"left", "right"};
    for (int c = 0; c < 2; ++c)
      lm[cam[c]] = {{"p1_px", {px[c][0].x - 5, px[c][0].y + 8}}, {"p2_px", {px[c][1].x + 5, px[c][1].y + 8}}};
    ASSERT_TRUE(b.session.editLandmark(lm, "test"));
    ASSERT_TRUE(b.session.engine()->waitIdle());
    ASSERT_TRUE(b.window.actions()->saveSession(path));
  }
  Workbench b2;
  b2.open(sceneDefault());
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  ASSERT_TRUE(b2.session.engine()->waitIdle(30000));
  ASSERT_TRUE(b2.errors.isEmpty()) << b2.errors.join("\n").toStdString();
  EXPECT_EQ(b2.session.landmarkJson(), lm);
  EXPECT_EQ(b2.frameIndex(), 4);
  const FramePtr f = b2.session.playback()->currentFrame();
  ASSERT_TRUE(f->target_ran);
  EXPECT_NEAR(f->target.landmark_px[0][0].y, lm["left"]["p1_px"][1].get<double>(),
              1e-9);  // the engine uses it
}

TEST(Session, OpensAVideoFile) {
  const std::string path = test::tempDir() + "/rect.avi";
  {
    cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {320, 240}, false);
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 5; ++i)
      w.write(test::drawPolygon({320, 240}, test::rotatedRect({150.0 + 2 * i, 120}, 140, 60, 20), 40, 210));
  }
  Workbench b;
  b.open(QString::fromStdString(path));
  ASSERT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
  EXPECT_EQ(b.session.source().kind, SourceSpec::Kind::Video);
  ASSERT_NE(b.session.playback()->currentFrame(), nullptr);
  EXPECT_EQ(b.session.playback()->currentFrame()->left_perception.status, PerceptionStatus::Ok);
  EXPECT_TRUE(b.session.playback()->currentFrame()->right_gray.empty());  // mono
  b.steps(2);
  EXPECT_EQ(b.frameIndex(), 2);
  EXPECT_TRUE(b.session.playback()->currentFrame()->grasp[0].valid);
}
