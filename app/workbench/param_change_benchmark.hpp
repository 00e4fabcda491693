#pragma once
// grasp-workbench --benchmark-param-change N: N edits of alpha_deg (150 <-> 160) on
// the frame on screen; prints the medians of the engine's re-run, of edit -> every
// viewer's data updated, and of edit -> updated and repainted (split into engine
// idle, pending plot replots and window repaint), and per plot / dock.
namespace gw::app {

class MainWindow;
class Session;

/// Returns the process exit status (1 when there is no frame to edit).
int runParamChangeBenchmark(MainWindow& window, Session& session, int edits);

}  // namespace gw::app
