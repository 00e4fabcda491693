// The landmark-calibration wizard, offscreen: on the rendered template of
// samples/scenes/landmark.json it learns exactly what algorithm 6.1 gives
// (differential test against learnLandmark), applies it as one undoable edit,
// writes the calibration file atomically, and refuses bad images with a reason.
#include <gtest/gtest.h>
#include <QFile>
#include <QFileInfo>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "camera/calibration_io.hpp"
#include "landmark_wizard.hpp"
#include "session.hpp"
#include "simulation/simulated_world.hpp"
#include "support/test_support.hpp"
#include "target/landmark.hpp"

using namespace gw;
using namespace gw::app;

namespace {

struct TemplatePair {
  QString left, right;
  StereoCalibration calib;
  cv::Mat l, r;
};

TemplatePair renderTemplate() {
  SimulatedWorld world(loadScene(test::sourceDir() + "/samples/scenes/landmark.json"));
  const auto f = world.next();
  TemplatePair t;
  t.l = f->left;
  t.r = f->right;
  t.calib = *world.calibration();
  t.left = QString::fromStdString(test::tempDir() + "/tpl_l.png");
  t.right = QString::fromStdString(test::tempDir() + "/tpl_r.png");
  cv::imwrite(t.left.toStdString(), t.l);
  cv::imwrite(t.right.toStdString(), t.r);
  return t;
}

void openScene(Session& s, const std::string& name) {
  s.openSource(SourceSpec::guess(QString::fromStdString(test::sourceDir() + "/samples/scenes/" + name)));
  ASSERT_TRUE(s.engine()->waitIdle(30000));
}

}  // namespace

TEST(LandmarkWizard, LearnsWhatAlgorithm61GivesAndAppliesItUndoably) {
  const TemplatePair t = renderTemplate();
  Session session;
  openScene(session, "landmark.json");  // the calibration is the scene's head
  LandmarkWizard wizard(&session);
  wizard.setImageFiles(t.left, t.right);
  wizard.setBorder(ImageBorder::Bottom);
  ASSERT_TRUE(wizard.learn()) << wizard.errorText().toStdString();
  const LandmarkLearningResult direct = learnLandmark(t.l, t.r, ImageBorder::Bottom, t.calib, std::nullopt);
  ASSERT_TRUE(direct.ok);
  const LandmarkSegment& lm = wizard.result()->landmark;
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) {
      EXPECT_DOUBLE_EQ(lm.p_px[c][i].x, direct.landmark.p_px[c][i].x);
      EXPECT_DOUBLE_EQ(lm.p_px[c][i].y, direct.landmark.p_px[c][i].y);
    }
  EXPECT_DOUBLE_EQ(lm.depth_m[0], direct.landmark.depth_m[0]);

  const QString out = QString::fromStdString(test::tempDir() + "/wizard_calib.json");
  QFile::remove(out);
  wizard.setSaveTo(out);
  ASSERT_TRUE(wizard.apply()) << wizard.errorText().toStdString();
  ASSERT_TRUE(session.engine()->waitIdle());
  EXPECT_EQ(session.landmarkJson(), landmarkToJson(lm));
  const auto saved = loadLandmark(out.toStdString());
  ASSERT_TRUE(saved.has_value());
  EXPECT_DOUBLE_EQ(saved->p_px[1][1].x, lm.p_px[1][1].x);
  EXPECT_NO_THROW(loadCalibration(out.toStdString()));
  EXPECT_FALSE(QFileInfo::exists(out + ".tmp"));

  // The engine uses it: the shown frame's target carries the learned segment.
  const FramePtr f = session.playback()->currentFrame();
  ASSERT_NE(f, nullptr);
  ASSERT_TRUE(f->target_ran);
  EXPECT_NEAR(f->target.landmark_px[0][0].x, lm.p_px[0][0].x, 1e-9);

  session.undoStack()->undo();
  ASSERT_TRUE(session.engine()->waitIdle());
  EXPECT_TRUE(session.landmarkJson().is_null());
}

TEST(LandmarkWizard, UsesTheFrameOnScreen) {
  const TemplatePair t = renderTemplate();
  Session session;
  openScene(session, "landmark.json");
  LandmarkWizard wizard(&session);
  wizard.useCurrentFrame();
  wizard.setKnownDepth(0.35);
  ASSERT_TRUE(wizard.learn()) << wizard.errorText().toStdString();
  EXPECT_DOUBLE_EQ(wizard.result()->landmark.depth_m[0], 0.35);  // given, not triangulated
  const LandmarkLearningResult direct = learnLandmark(t.l, t.r, ImageBorder::Bottom, t.calib, 0.35);
  EXPECT_DOUBLE_EQ(wizard.result()->landmark.p_px[0][0].x, direct.landmark.p_px[0][0].x);
}

TEST(LandmarkWizard, BadImagesGiveAReasonAndChangeNothing) {
  const TemplatePair t = renderTemplate();
  Session session;
  openScene(session, "default.json");
  LandmarkWizard wizard(&session);

  const std::string broken = test::tempDir() + "/broken_tpl.png";
  std::ofstream(broken) << "not an image";
  wizard.setImageFiles(QString::fromStdString(broken), t.right);
  EXPECT_FALSE(wizard.learn());
  EXPECT_TRUE(wizard.errorText().contains("broken_tpl.png")) << wizard.errorText().toStdString();
  EXPECT_TRUE(wizard.errorText().contains("not a readable image"));

  wizard.setImageFiles(t.left, QString::fromStdString(test::tempDir() + "/missing.png"));
  EXPECT_FALSE(wizard.learn());
  EXPECT_TRUE(wizard.errorText().contains("no such file"));

  // An image with no rectangle: the default scene's wrench is not a template.
  const FramePtr f = session.playback()->currentFrame();
  ASSERT_NE(f, nullptr);
  wizard.useCurrentFrame();
  EXPECT_FALSE(wizard.learn());
  EXPECT_TRUE(wizard.errorText().contains("cannot learn the landmark")) << wizard.errorText().toStdString();
  EXPECT_FALSE(wizard.apply());
  EXPECT_TRUE(session.landmarkJson().is_null());
}
