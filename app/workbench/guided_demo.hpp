#pragma once
// Help > Guided demo: steps with explanatory text that walk a class
// through the grasp-stability criteria alpha, beta and gamma (thesis 5.2.6) on
// the sample objects, with the workbench's own widgets. Steps come from a JSON
// file (resources/guided_demo.json, read from the source tree so that a teacher
// can add a step without rebuilding; the copy compiled into the resources is the
// fallback). Format:
//   {"steps": [{"title": "...", "text": "... (HTML)",
//               "scene": "scenes/default.json"   (optional, relative to samples/),
//               "parameters": {"alpha_deg": 160, ...}        (optional),
//               "layers": {"left_image": {"regions": true}}  (optional, panel states),
//               "polygon": [[x, y], ...]   (optional: teach on this polygon, image px),
//               "points": [[x1, y1], [x2, y2]]  (optional: grasp points, snapped to the contour),
//               "show": ["teaching", "qualityMap"]  (optional: docks brought to front)}]}
#include <QDialog>
#include <QString>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <vector>

class QLabel;
class QPushButton;
class QTextBrowser;

namespace gw::app {

class Session;

struct DemoStep {
  QString title, text, scene;
  nlohmann::json parameters = nlohmann::json::object();
  nlohmann::json layers = nlohmann::json::object();
  std::vector<cv::Point2d> polygon;
  std::vector<cv::Point2d> points;
  QStringList show;
};

/// Parses the steps of `json`; InputError naming `path` (and the step) for
/// malformed content: not an object, no steps, a step without title or text,
/// wrong types, a polygon with < 3 vertices, points not exactly 2.
std::vector<DemoStep> parseDemoSteps(const nlohmann::json& json, const QString& path);
/// Reads and parses the file (":/" resource paths too); InputError for unreadable or malformed files.
std::vector<DemoStep> loadDemoSteps(const QString& path);
/// The steps file: $GW_GUIDED_DEMO, else resources/guided_demo.json of the data folder (the source tree's
/// in a build tree, common/install_layout.hpp), else the resource copy.
QString defaultDemoPath();

/// Non-modal dialog stepping through the demo; each step is applied through the
/// Session (scene, undoable parameter edits, panel states, teaching object and
/// points). `raise_dock` brings a dock (object name) to the front.
class GuidedDemoDialog : public QDialog {
  Q_OBJECT
 public:
  GuidedDemoDialog(Session* session, std::vector<DemoStep> steps,
                   std::function<void(const QString&)> raise_dock, QWidget* parent);
  int stepIndex() const { return index_; }
  int stepCount() const { return static_cast<int>(steps_.size()); }
  void goTo(int index);

 private:
  void apply(const DemoStep& s);
  void placePoints(const DemoStep& s);
  Session* session_;
  std::vector<DemoStep> steps_;
  std::function<void(const QString&)> raise_dock_;
  int index_ = -1;
  QLabel* title_ = nullptr;
  QTextBrowser* text_ = nullptr;
  QPushButton *back_ = nullptr, *next_ = nullptr;
  bool points_pending_ = false;
};

}  // namespace gw::app
