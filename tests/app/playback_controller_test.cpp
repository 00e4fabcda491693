// EngineClient and PlaybackController without a window: request bookkeeping with
// the worker thread, and the playback state machine (play, pause, step, jump,
// batch run, end of the source, rates).
#include <gtest/gtest.h>
#include <QElapsedTimer>
#include <QSignalSpy>

#include "engine_client.hpp"
#include "playback_controller.hpp"
#include "support/test_support.hpp"

using namespace gw;
using namespace gw::app;

namespace {

QString samplePath(const std::string& rel) {
  return QString::fromStdString(gw::test::sourceDir() + "/" + rel);
}

/// An engine and a playback wired as the Session wires them.
struct Player {
  EngineClient engine;
  PlaybackController playback{&engine};
  QStringList messages;
  Player() {
    QObject::connect(&engine, &EngineClient::sourceOpened, &playback,
                     [this](const SourceSpec&, const QString&, int frames, bool,
                            const std::optional<StereoCalibration>&) { playback.sourceOpened(frames); });
    QObject::connect(&playback, &PlaybackController::logMessage,
                     [this](LogLevel, const QString& m) { messages << m; });
  }
  void open(const std::string& rel) {
    engine.open(SourceSpec::guess(samplePath(rel)));
    ASSERT_TRUE(engine.waitIdle(30000));
  }
  int frameIndex() const { return playback.currentFrame() ? playback.currentFrame()->frame_index : -1; }
};

}  // namespace

TEST(EngineClient, OpensASourceAndDeliversRequestedFrames) {
  EngineClient engine;
  EXPECT_TRUE(engine.defaultParameters().has("alpha_deg"));
  QSignalSpy opened(&engine, &EngineClient::sourceOpened), frames(&engine, &EngineClient::frameReady),
      done(&engine, &EngineClient::framesDone), busy(&engine, &EngineClient::busyChanged);
  engine.open(SourceSpec::guess(samplePath("samples/scenes/default.json")));
  EXPECT_TRUE(engine.busy());
  ASSERT_TRUE(engine.waitIdle(30000));
  ASSERT_EQ(opened.count(), 1);
  EXPECT_TRUE(opened.first().at(3).toBool());  // the simulated head is stereo
  engine.requestFrames(3);
  EXPECT_TRUE(engine.framesPending());
  ASSERT_TRUE(engine.waitIdle(30000));
  EXPECT_FALSE(engine.framesPending());
  EXPECT_EQ(frames.count(), 3);
  EXPECT_EQ(done.count(), 1);
  ASSERT_GE(busy.count(), 2);
  EXPECT_TRUE(busy.first().at(0).toBool());
  EXPECT_FALSE(busy.last().at(0).toBool());
}

TEST(EngineClient, ReRunsAreCoalescedToOneInWorkAndOneWanted) {
  EngineClient engine;
  engine.open(SourceSpec::guess(samplePath("samples/scenes/default.json")));
  engine.requestFrames(1);
  ASSERT_TRUE(engine.waitIdle(30000));
  QSignalSpy frames(&engine, &EngineClient::frameReady), wanted(&engine, &EngineClient::reprocessWanted);
  for (int i = 0; i < 5; ++i) engine.reprocess(-1);
  EXPECT_TRUE(engine.reprocessQueued());
  ASSERT_TRUE(engine.waitIdle(30000));
  EXPECT_EQ(frames.count(), 1);  // only the first was sent; the rest asked for one more
  EXPECT_EQ(wanted.count(), 1);
  EXPECT_TRUE(frames.first().at(0).value<FramePtr>()->reprocessed);
  EXPECT_FALSE(engine.reprocessQueued());
}

TEST(PlaybackController, PlayPauseAndSteps) {
  Player p;
  p.open("samples/scenes/default.json");
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
  EXPECT_EQ(p.frameIndex(), 0);
  QSignalSpy playing(&p.playback, &PlaybackController::playingChanged);
  p.playback.setFps(240);
  p.playback.play();
  EXPECT_EQ(p.playback.state(), PlaybackState::Playing);
  QElapsedTimer t;
  t.start();
  while (p.frameIndex() < 3 && t.elapsed() < 30000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  p.playback.pause();
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
  ASSERT_TRUE(p.engine.waitIdle(30000));
  ASSERT_EQ(playing.count(), 2);
  EXPECT_TRUE(playing.at(0).at(0).toBool());
  EXPECT_FALSE(playing.at(1).at(0).toBool());
  const int last = p.frameIndex();
  ASSERT_GE(last, 3);
  p.playback.stepBack();
  EXPECT_EQ(p.frameIndex(), last - 1);
  EXPECT_FALSE(p.engine.busy());  // a kept frame: no engine work
  p.playback.stepForward();
  EXPECT_EQ(p.frameIndex(), last);
  p.playback.stepForward();  // past the kept frames: one new frame
  ASSERT_TRUE(p.engine.waitIdle(30000));
  EXPECT_EQ(p.frameIndex(), last + 1);
  EXPECT_EQ(p.playback.historySize(), last + 2);
}

TEST(PlaybackController, BatchRunIsARunningStateThatEndsPaused) {
  Player p;
  p.open("samples/scenes/default.json");
  QSignalSpy progress(&p.playback, &PlaybackController::progress);
  p.playback.runBatch(12);
  EXPECT_EQ(p.playback.state(), PlaybackState::Running);
  p.playback.play();  // ignored while running, with a message
  EXPECT_EQ(p.playback.state(), PlaybackState::Running);
  EXPECT_TRUE(p.messages.last().contains("Esc cancels")) << p.messages.join("\n").toStdString();
  ASSERT_TRUE(p.engine.waitIdle(60000));
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
  EXPECT_EQ(p.frameIndex(), 12);
  EXPECT_EQ(progress.first().at(1).toInt(), 12);
  EXPECT_EQ(progress.last().at(1).toInt(), 0);
  // Jump back to a kept frame: shown at once; forward past the history: a run.
  p.playback.jumpToFrame(4);
  EXPECT_EQ(p.frameIndex(), 4);
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
  p.playback.jumpToFrame(15);
  EXPECT_EQ(p.playback.state(), PlaybackState::Running);
  ASSERT_TRUE(p.engine.waitIdle(60000));
  EXPECT_EQ(p.frameIndex(), 15);
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
}

TEST(PlaybackController, EndOfASingleImageSourceStopsPlayback) {
  Player p;
  QSignalSpy ended(&p.playback, &PlaybackController::sourceEnded);
  p.open("samples/images/pic1.png");  // one frame: the next request finds the end
  ASSERT_EQ(p.frameIndex(), 0);
  p.playback.stepForward();
  ASSERT_TRUE(p.engine.waitIdle(30000));
  EXPECT_EQ(p.frameIndex(), 0);
  EXPECT_EQ(ended.count(), 1);
  EXPECT_TRUE(p.playback.atSourceEnd());
  p.playback.play();  // nothing more to play, loop off
  EXPECT_EQ(p.playback.state(), PlaybackState::Paused);
  ASSERT_FALSE(p.messages.isEmpty());
  EXPECT_TRUE(p.messages.last().contains("restart (Home) or enable loop"));
  p.playback.restart();
  ASSERT_TRUE(p.engine.waitIdle(30000));
  EXPECT_FALSE(p.playback.atSourceEnd());  // reopened: the end is found again on the next request
  EXPECT_EQ(p.playback.historySize(), 1);
  EXPECT_EQ(p.frameIndex(), 0);
}

TEST(PlaybackController, RatesAreClampedAndSetTheTimer) {
  EngineClient engine;
  PlaybackController playback(&engine);
  playback.setFps(20);
  playback.setSpeed(0.5);
  EXPECT_EQ(playback.timerIntervalMs(), 100);
  playback.setFps(1000);
  EXPECT_DOUBLE_EQ(playback.fps(), 240);
  playback.setSpeed(100);
  EXPECT_DOUBLE_EQ(playback.speed(), 20);
  playback.setFps(0);
  EXPECT_DOUBLE_EQ(playback.fps(), 0.5);
  EXPECT_STREQ(stateName(PlaybackState::PlayingBehind), "playing (behind)");
}
