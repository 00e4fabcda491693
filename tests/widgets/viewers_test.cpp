#include <gtest/gtest.h>
#include <QSignalSpy>
#include <QTableView>

#include <opencv2/imgproc.hpp>

#include "perception/perception.hpp"
#include "widgets/frame_overlays.hpp"
#include "widgets/grasp_table.hpp"
#include "widgets/histogram_plot.hpp"
#include "widgets/image_view.hpp"
#include "widgets/log_view.hpp"

using namespace gw;

TEST(ImageView, CompositeDrawsVisibleLayersOnly) {
  widgets::ImageView view;
  QImage img(40, 30, QImage::Format_Grayscale8);
  img.fill(0);
  view.setImage(img);
  widgets::OverlayShape s;
  s.kind = widgets::OverlayShape::Kind::Rect;
  s.rect = QRectF(5, 5, 10, 10);
  s.color = Qt::red;
  s.fill = Qt::red;
  view.setLayers({widgets::OverlayLayer{"target", "t", {s}}});
  EXPECT_EQ(QColor(view.renderComposite().pixel(10, 10)), QColor(Qt::red));
  view.setLayerVisible("target", false);
  EXPECT_EQ(qGray(view.renderComposite().pixel(10, 10)), 0);
}

TEST(LogView, RepeatedMessagesAreFolded) {
  widgets::LogView log;
  for (int i = 0; i < 50; ++i) log.append(widgets::LogLevel::Warning, "tracking lost");
  log.append(widgets::LogLevel::Error, "cannot read x.png");
  EXPECT_EQ(log.lineCount(), 2);
  EXPECT_TRUE(log.text().contains("(x50)"));
}

namespace {
std::shared_ptr<FrameResult> frameWithGrasps() {
  auto f = std::make_shared<FrameResult>();
  Grasp good, bad;
  good.eval.quality = 0.2;
  bad.eval.gamma_px = 80;
  bad.eval.failed_count = 1;
  CriterionCheck c;
  c.criterion = Criterion::Gamma;
  c.failed = true;
  c.value = 80;
  c.threshold = 25;
  c.excess = 55;
  bad.eval.checks = {c};
  f->left_search.grasps = {good, bad};
  f->left_search.selected = 0;
  f->left_search.status = GraspSearchStatus::Ok;
  return f;
}
}  // namespace

TEST(GraspTable, RowsPerGraspFailingCriteriaInRedAndSelectionSignal) {
  widgets::GraspTable table;
  table.setFrame(frameWithGrasps(), -1);
  ASSERT_EQ(table.rowCount(), 2);
  auto* model = table.view()->model();
  const QModelIndex gamma_bad = model->index(1, 6), gamma_ok = model->index(0, 6);
  EXPECT_EQ(model->data(gamma_bad, Qt::ForegroundRole).value<QColor>(), QColor(200, 0, 0));
  EXPECT_TRUE(model->data(gamma_bad, Qt::FontRole).value<QFont>().bold());
  EXPECT_FALSE(model->data(gamma_ok, Qt::ForegroundRole).isValid());
  QSignalSpy spy(&table, &widgets::GraspTable::graspSelected);
  table.view()->selectRow(1);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toInt(), 1);
  EXPECT_TRUE(table.toCsv().contains("gamma"));
}

TEST(GraspTable, EveryQualityTermHasAColumnAndACsvField) {
  auto f = frameWithGrasps();
  f->left_search.grasps[0].eval.terms.torque = 0.25;
  f->left_search.grasps[0].eval.terms.gap = 0.5;
  widgets::GraspTable table;
  table.setFrame(f, -1);
  auto* model = table.view()->model();
  int torque = -1, gap = -1;
  for (int c = 0; c < model->columnCount(); ++c) {
    const QString h = model->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
    if (h == "torque") torque = c;
    if (h == "gap") gap = c;
  }
  ASSERT_GE(torque, 0);
  ASSERT_GE(gap, 0);
  EXPECT_EQ(model->data(model->index(0, torque)).toString(), "0.250");
  EXPECT_EQ(model->data(model->index(0, gap)).toString(), "0.500");
  EXPECT_EQ(model->headerData(model->columnCount() - 1, Qt::Horizontal, Qt::DisplayRole).toString(),
            "failing criteria");
  const QStringList lines = table.toCsv().split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 3);
  const QStringList head = lines[0].split(','), row = lines[1].split(',');
  ASSERT_EQ(head.size(), row.size()) << lines[1].toStdString();
  EXPECT_EQ(row[head.indexOf("q_gap")], "0.5");
  EXPECT_EQ(row[head.indexOf("q_torque")], "0.25");
}

TEST(HistogramPlot, ShowsTheThresholdOfTheChosenSide) {
  auto f = std::make_shared<FrameResult>();
  f->left_perception.binarization.histogram.assign(256, 1);
  f->left_perception.binarization.threshold = 99;
  f->right_perception.binarization.histogram.assign(256, 1);
  f->right_perception.binarization.threshold = 42;
  widgets::HistogramPlot plot;
  plot.setFrame(f);
  EXPECT_EQ(plot.shownThreshold(), 99);
  plot.setSide(1);
  EXPECT_EQ(plot.shownThreshold(), 42);
}

TEST(HistogramPlot, FloorModelFrameShowsTheHistogramWithoutAThreshold) {
  // A cap-like bright disc on a speckled gray floor: auto leaves the threshold for the
  // floor model; the histogram (and the analysis that made auto leave) is still shown.
  cv::Mat1b img(240, 320, uchar(180));
  cv::RNG rng(3);
  for (int i = 0; i < 3000; ++i) img(rng.uniform(0, 240), rng.uniform(0, 320)) = 60;
  cv::circle(img, cv::Point(160, 120), 25, cv::Scalar(230), cv::FILLED);
  auto f = std::make_shared<FrameResult>();
  f->left_perception = perceive(img);
  ASSERT_NE(f->left_perception.segmentation.used, SegmentationMethod::Threshold)
      << f->left_perception.message;
  ASSERT_EQ(f->left_perception.binarization.histogram.size(), 256u);
  EXPECT_EQ(f->left_perception.binarization.smoothed_histogram.size(), 256u);
  widgets::HistogramPlot plot;
  plot.setFrame(f);
  EXPECT_EQ(plot.shownThreshold(), -1);
  EXPECT_TRUE(plot.infoText().startsWith("no gray threshold: floor_model")) << plot.infoText().toStdString();
}

TEST(FrameOverlays, NearestContourPointAndLayers) {
  FrameResult f;
  ObjectDescription obj;
  Contour c;
  for (int i = 0; i < 40; ++i) c.points.push_back({10.0 + i, 20.0});
  obj.contours.push_back(c);
  obj.moments.area_px2 = 100;
  f.left_perception.objects.push_back(obj);
  f.left_perception.selected = 0;
  const auto [ci, pi] = widgets::nearestContourPoint(f, 0, QPointF(15.2, 21), 5);
  EXPECT_EQ(ci, 0);
  EXPECT_EQ(pi, 5);
  EXPECT_EQ(widgets::nearestContourPoint(f, 0, QPointF(15, 60), 5).first, -1);
  widgets::OverlayOptions opt;
  const auto layers = widgets::buildOverlays(f, opt);
  bool has_contour = false;
  for (const auto& l : layers) has_contour |= l.id == "contours_external" && !l.shapes.empty();
  EXPECT_TRUE(has_contour);
}
