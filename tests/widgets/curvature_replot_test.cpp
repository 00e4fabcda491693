// The curvature plot is not rebuilt while the search result it shows is unchanged
// (tracking frames carry a copy of the last search), and is rebuilt when it changes.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include "widgets/curvature_plot.hpp"

using namespace gw;

namespace {
std::shared_ptr<FrameResult> searchFrame(int n, double dip) {
  auto f = std::make_shared<FrameResult>();
  std::vector<double> c(static_cast<std::size_t>(n), 178.0);
  c[static_cast<std::size_t>(n / 2)] = dip;
  f->left_search.curvature_deg = {c};
  GraspRegion r;
  r.first = n / 2 - 2;
  r.last = n / 2 + 2;
  f->left_search.regions = {r};
  return f;
}
}  // namespace

TEST(CurvaturePlot, SameSearchNoRebuildChangedSearchRebuilt) {
  widgets::CurvaturePlot plot;
  plot.setFrame(searchFrame(50, 120), 160, -1);
  ASSERT_EQ(plot.pointCount(), 50);
  plot.plot()->graph(0)->setName("kept");        // a rebuild would create a new graph
  plot.setFrame(searchFrame(50, 120), 160, -1);  // a copy of the same search
  EXPECT_EQ(plot.plot()->graph(0)->name(), "kept");
  plot.setFrame(searchFrame(50, 110), 160, -1);  // new curvature
  EXPECT_DOUBLE_EQ(plot.plot()->graph(0)->data()->at(25)->value, 110);
  plot.setFrame(searchFrame(50, 110), 150, -1);  // new alpha threshold
  bool line_at_150 = false;
  for (int i = 0; i < plot.plot()->itemCount(); ++i)
    if (auto* l = qobject_cast<QCPItemStraightLine*>(plot.plot()->item(i)))
      line_at_150 |= l->point1->coords().y() == 150;
  EXPECT_TRUE(line_at_150);
  plot.setFrame(searchFrame(60, 110), 150, -1);
  EXPECT_EQ(plot.pointCount(), 60);
}
