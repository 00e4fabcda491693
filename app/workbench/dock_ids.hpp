#pragma once
// The id of every dock of the workbench: its object name, under which Qt saves it in a layout
// (QMainWindow::saveState), grasp-workbench --dock / --raise-docks and the guided demo's
// "show" name it, and MainWindow's typed accessors find it. Each is declared once, here; the
// dock's constructor, its row of the dock table (dock_registry.cpp) and the accessors use the
// constant, so a misspelt id does not compile.
namespace gw::app::dock_id {

inline constexpr char kParameters[] = "parameters";
inline constexpr char kLeftImage[] = "leftImage";
inline constexpr char kRightImage[] = "rightImage";
inline constexpr char kCurvature[] = "curvature";
inline constexpr char kGraspTable[] = "graspTable";
inline constexpr char kHistogram[] = "histogram";
inline constexpr char kObjects[] = "objects";
inline constexpr char kVelocity[] = "velocity";
inline constexpr char kTrajectories[] = "trajectories";
inline constexpr char kTracking[] = "tracking";
inline constexpr char kLog[] = "log";
inline constexpr char kContour[] = "contour";
inline constexpr char kTeaching[] = "teaching";
inline constexpr char kExecution[] = "execution";
inline constexpr char kQualityMap[] = "qualityMap";
inline constexpr char kExperiments[] = "experiments";
inline constexpr char kBenchmark[] = "benchmark";

}  // namespace gw::app::dock_id
