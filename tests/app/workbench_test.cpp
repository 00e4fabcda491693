// The workbench driven like a user would, offscreen: default scene, parameter
// edits (with undo/redo), stepping back, sessions (round trip, corrupt, newer).
#include <gtest/gtest.h>
#include <QFile>
#include <QMenu>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "docks.hpp"
#include "main_window.hpp"
#include "pipeline/frame_csv.hpp"
#include "session.hpp"
#include "session_file.hpp"
#include "support/test_support.hpp"
#include "widgets/curvature_plot.hpp"
#include "widgets/grasp_table.hpp"
#include "widgets/histogram_plot.hpp"
#include "widgets/image_panel.hpp"
#include "widgets/log_view.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::sceneDefault;
using gw::test::Workbench;

namespace {

/// A dark rotated rectangle on a bright background, written as PNG.
QString rectangleImage() {
  const std::string path = test::tempDir() + "/rect.png";
  cv::Mat1b img = test::drawPolygon({320, 240}, test::rotatedRect({160, 120}, 140, 60, 20), 40, 210);
  cv::imwrite(path, img);
  return QString::fromStdString(path);
}

}  // namespace

TEST(Workbench, OpensOnTheDefaultSceneAndShowsEveryViewer) {
  Workbench w;
  w.open(sceneDefault());
  ASSERT_TRUE(w.errors.isEmpty()) << w.errors.join("\n").toStdString();
  const FramePtr f = w.session.playback()->currentFrame();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->frame_index, 0);
  EXPECT_FALSE(f->left_gray.empty());
  EXPECT_FALSE(w.window.imageDock(0)->panel()->view()->image().isNull());
  EXPECT_FALSE(w.window.imageDock(0)->panel()->view()->layers().empty());
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), f->left_perception.binarization.threshold);
  if (!f->left_search.curvature_deg.empty())
    EXPECT_EQ(w.window.curvatureDock()->plot()->pointCount(),
              static_cast<int>(f->left_search.curvature_deg[0].size()));
  EXPECT_EQ(w.window.graspTableDock()->table()->rowCount(), static_cast<int>(f->left_search.grasps.size()));
  EXPECT_TRUE(w.window.workbenchStatusBar()->text().contains("frame 0"));
}

TEST(Workbench, ShowsAColourImageInColourAndAGrayOneInGray) {
  const std::string path = test::tempDir() + "/colour_rect.png";
  cv::Mat3b img(240, 320, cv::Vec3b(200, 200, 200));
  img(cv::Rect(100, 80, 120, 60)).setTo(cv::Vec3b(40, 60, 200));  // BGR: a red rectangle
  ASSERT_TRUE(cv::imwrite(path, img));
  Workbench w;
  w.open(QString::fromStdString(path));
  ASSERT_TRUE(w.errors.isEmpty()) << w.errors.join("\n").toStdString();
  const QImage shown = w.window.imageDock(0)->panel()->view()->image();
  ASSERT_FALSE(shown.isNull());
  EXPECT_FALSE(shown.isGrayscale());
  EXPECT_EQ(shown.pixelColor(160, 110), QColor(200, 60, 40));
  Workbench g;
  g.open(rectangleImage());
  EXPECT_TRUE(g.window.imageDock(0)->panel()->view()->image().isGrayscale());
}

TEST(Workbench, ParameterChangeRerunsTheFrameAndUpdatesViewersWithUndoRedo) {
  Workbench w;
  w.open(rectangleImage());
  ASSERT_NE(w.session.playback()->currentFrame(), nullptr);
  const int auto_threshold = w.session.playback()->currentFrame()->left_perception.binarization.threshold;
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), auto_threshold);

  ASSERT_TRUE(w.session.editParameter("threshold_method", ParamValue(std::string("manual"))));
  ASSERT_TRUE(w.session.editParameter("manual_threshold", ParamValue(std::int64_t{77})));
  ASSERT_TRUE(w.session.engine()->waitIdle());
  EXPECT_TRUE(w.session.playback()->currentFrame()->reprocessed);
  EXPECT_EQ(w.session.playback()->currentFrame()->left_perception.binarization.threshold, 77);
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), 77);
  EXPECT_GE(w.session.playback()->lastEditLatencyMs(), 0.0);

  w.session.undoStack()->undo();  // manual_threshold back to its previous value
  w.session.undoStack()->undo();  // threshold_method back to valley
  ASSERT_TRUE(w.session.engine()->waitIdle());
  EXPECT_EQ(w.session.parameters().getString("threshold_method"), "valley");
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), auto_threshold);
  w.session.undoStack()->redo();
  w.session.undoStack()->redo();
  ASSERT_TRUE(w.session.engine()->waitIdle());
  EXPECT_EQ(w.session.parameters().getInt("manual_threshold"), 77);
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), 77);
}

TEST(Workbench, BadParameterAndUnreadableFileAreLoggedAndStateKept) {
  Workbench w;
  w.open(rectangleImage());
  const FramePtr before = w.session.playback()->currentFrame();
  EXPECT_FALSE(w.session.editParameter("alpha_deg", ParamValue(1000.0)));
  EXPECT_DOUBLE_EQ(w.session.parameters().getDouble("alpha_deg"), 160.0);
  const std::string bad = test::tempDir() + "/broken.png";
  std::ofstream(bad) << "this is not a png";
  w.open(QString::fromStdString(bad));
  EXPECT_GE(w.errors.size(), 2);
  EXPECT_EQ(w.session.playback()->currentFrame(), before);  // the old source and frame stay
}

TEST(Workbench, SteppingBackShowsTheEarlierResult) {
  Workbench w;
  w.open(sceneDefault());
  for (int i = 0; i < 3; ++i) {
    w.session.playback()->stepForward();
    ASSERT_TRUE(w.session.engine()->waitIdle());
  }
  ASSERT_EQ(w.frameIndex(), 3);
  const FramePtr f1 = w.session.playback()->historyAt(1);
  w.session.playback()->stepBack();
  w.session.playback()->stepBack();
  EXPECT_EQ(w.frameIndex(), 1);
  EXPECT_EQ(w.session.playback()->currentFrame(), f1);  // exactly what was computed then
  EXPECT_EQ(w.window.histogramDock()->plot()->shownThreshold(), f1->left_perception.binarization.threshold);
  w.session.playback()->stepForward();
  EXPECT_EQ(w.frameIndex(), 2);
  w.session.playback()->jumpToFrame(6);
  ASSERT_TRUE(w.session.engine()->waitIdle());
  EXPECT_EQ(w.frameIndex(), 6);
}

TEST(Workbench, SessionRoundTrips) {
  const QString path = QString::fromStdString(test::tempDir() + "/s.gwsession");
  const QString img = rectangleImage();
  {
    Workbench w;
    w.open(img);
    ASSERT_TRUE(w.session.editParameter("alpha_deg", ParamValue(150.0)));
    ASSERT_TRUE(w.session.editParameter("sampling_m", ParamValue(std::int64_t{5})));
    ASSERT_TRUE(w.session.engine()->waitIdle());
    for (QAction* a : w.window.imageDock(0)->panel()->layersMenu()->actions())
      if (a->objectName() == "mask") a->setChecked(true);
    ASSERT_TRUE(w.window.actions()->saveSession(path));
  }
  Workbench w2;
  w2.open(sceneDefault());
  ASSERT_TRUE(w2.window.actions()->loadSession(path));
  ASSERT_TRUE(w2.session.engine()->waitIdle());
  EXPECT_EQ(w2.session.source().path, img);
  EXPECT_EQ(w2.session.source().kind, SourceSpec::Kind::Image);
  EXPECT_DOUBLE_EQ(w2.session.parameters().getDouble("alpha_deg"), 150.0);
  EXPECT_EQ(w2.session.parameters().getInt("sampling_m"), 5);
  EXPECT_TRUE(w2.window.imageDock(0)->panel()->view()->layerVisible("mask"));
  EXPECT_EQ(w2.frameIndex(), 0);
  EXPECT_EQ(sessionToJson(w2.session)["parameters"], [&] {
    std::ifstream in(path.toStdString());
    return nlohmann::json::parse(in)["parameters"];
  }());
}

TEST(Workbench, CorruptOrNewerSessionIsRefusedAndStateKept) {
  Workbench w;
  w.open(rectangleImage());
  ASSERT_TRUE(w.session.editParameter("alpha_deg", ParamValue(155.0)));
  ASSERT_TRUE(w.session.engine()->waitIdle());
  const SourceSpec src = w.session.source();
  const std::string dir = test::tempDir();
  std::ofstream(dir + "/corrupt.gwsession")
      << "{\"format\": \"grasp-workbench-session\", \"version\": 1, \"param";
  std::ofstream(dir + "/newer.gwsession")
      << nlohmann::json{{"format", "grasp-workbench-session"}, {"version", 99}}.dump();
  std::ofstream(dir + "/badparam.gwsession") << nlohmann::json{
      {"format", "grasp-workbench-session"},
      {"version", 1},
      {"parameters", {{"alpha_deg", 999}}}}.dump();
  for (const char* name : {"corrupt.gwsession", "newer.gwsession", "badparam.gwsession"}) {
    SCOPED_TRACE(name);
    const int errors_before = static_cast<int>(w.errors.size());
    EXPECT_FALSE(w.window.actions()->loadSession(QString::fromStdString(dir + "/" + name)));
    EXPECT_GT(w.errors.size(), errors_before);
    EXPECT_TRUE(w.errors.back().contains("refused"));
    EXPECT_DOUBLE_EQ(w.session.parameters().getDouble("alpha_deg"), 155.0);
    EXPECT_EQ(w.session.source(), src);
  }
  EXPECT_TRUE(w.errors.join(" ").contains("newer"));
}

TEST(Workbench, ExportsTheKeptHistoryAsPerFrameCsv) {
  Workbench w;
  w.open(sceneDefault());
  w.steps(3);
  const std::string path = gw::test::tempDir() + "/frames.csv";
  ASSERT_TRUE(w.window.actions()->exportFramesCsv(QString::fromStdString(path)));
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);                         // header + frames 0..3
  EXPECT_EQ(lines[0] + "\n", gw::FrameCsv::header());  // the same columns as grasp-cli servo --csv
  EXPECT_TRUE(w.errors.isEmpty()) << w.errors.join("\n").toStdString();
  EXPECT_FALSE(w.window.actions()->exportFramesCsv("/nonexistent/dir/frames.csv"));
  EXPECT_FALSE(w.errors.isEmpty());  // logged, not thrown
}
