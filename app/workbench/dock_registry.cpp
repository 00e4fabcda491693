#include "dock_registry.hpp"

#include "benchmark_dock.hpp"
#include "contour_dock.hpp"
#include "dock_ids.hpp"
#include "execution_dock.hpp"
#include "experiments_dock.hpp"
#include "objects_dock.hpp"
#include "teaching_docks.hpp"

namespace gw::app {

namespace {

template <class D>
SessionDock* make(QWidget* parent) {
  return new D(parent);
}
template <int Side>
SessionDock* makeImage(QWidget* parent) {
  return new ImageDock(Side, parent);
}

constexpr auto L = Qt::LeftDockWidgetArea, R = Qt::RightDockWidgetArea;
using P = DockPlace;
namespace id = dock_id;

// Default layout: parameters on the left; the two images on top; plots and tables below,
// tabbed in three groups; teaching mode and the execution behind the right image.
// Sizes: MainWindow::applyDefaultSizes().
const DockRow kDockRows[] = {
    // id, place, of, area, scrolls, raised, factory
    {id::kParameters, P::Area, nullptr, L, false, false, &make<ParameterDock>},
    {id::kLeftImage, P::Area, nullptr, R, false, false, &makeImage<0>},
    {id::kRightImage, P::Right, id::kLeftImage, R, false, true, &makeImage<1>},
    {id::kCurvature, P::Below, id::kLeftImage, R, false, true, &make<CurvatureDock>},
    {id::kGraspTable, P::Below, id::kRightImage, R, false, true, &make<GraspTableDock>},
    {id::kHistogram, P::Right, id::kCurvature, R, false, true, &make<HistogramDock>},
    {id::kObjects, P::Tab, id::kGraspTable, R, false, false, &make<ObjectsDock>},
    {id::kVelocity, P::Tab, id::kObjects, R, false, false, &make<VelocityDock>},
    {id::kTrajectories, P::Tab, id::kVelocity, R, false, false, &make<TrajectoryDock>},
    {id::kTracking, P::Tab, id::kHistogram, R, false, false, &make<TrackingDock>},
    {id::kLog, P::Tab, id::kTracking, R, false, false, &make<LogDock>},
    {id::kContour, P::Tab, id::kCurvature, R, true, false, &make<ContourDock>},  // thesis 4.3-4.5
    {id::kTeaching, P::Tab, id::kRightImage, R, true, false, &make<TeachingDock>},
    {id::kExecution, P::Tab, id::kTeaching, R, true, false, &make<ExecutionDock>},
    {id::kQualityMap, P::Tab, id::kTrajectories, R, false, false, &make<QualityMapDock>},
    {id::kExperiments, P::Tab, id::kQualityMap, R, true, false, &make<ExperimentsDock>},
    {id::kBenchmark, P::Tab, id::kExperiments, R, true, false, &make<BenchmarkDock>},
};

}  // namespace

std::span<const DockRow> dockRows() { return kDockRows; }

QString dockViewActionId(const char* dock_id) {
  QString s = QString::fromLatin1(dock_id);
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return "action" + s + "View";
}

}  // namespace gw::app
