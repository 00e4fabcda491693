#include "guided_demo.hpp"

#include <QDir>
#include <QFile>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "common/error.hpp"
#include "common/install_layout.hpp"
#include "grasp/pair_inspection.hpp"
#include "session.hpp"
#include "source_spec.hpp"
#include "teaching_model.hpp"

namespace gw::app {
namespace {

std::vector<cv::Point2d> pointList(const nlohmann::json& a, const std::string& where, const QString& path) {
  std::vector<cv::Point2d> out;
  if (!a.is_array()) throw InputError(path.toStdString(), where + " must be an array of [x, y]");
  for (const auto& v : a) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw InputError(path.toStdString(), where + " must be an array of [x, y] numbers");
    out.emplace_back(v[0].get<double>(), v[1].get<double>());
  }
  return out;
}

QString text(const nlohmann::json& s, const char* key, const std::string& where, const QString& path,
             bool required) {
  if (!s.contains(key)) {
    if (required) throw InputError(path.toStdString(), where + " has no \"" + key + "\"");
    return {};
  }
  if (!s[key].is_string()) throw InputError(path.toStdString(), where + ": \"" + key + "\" must be a string");
  return QString::fromStdString(s[key].get<std::string>());
}

}  // namespace

std::vector<DemoStep> parseDemoSteps(const nlohmann::json& j, const QString& path) {
  const std::string p = path.toStdString();
  if (!j.is_object() || !j.contains("steps") || !j["steps"].is_array())
    throw InputError(p, "expected an object with a \"steps\" array");
  if (j["steps"].empty()) throw InputError(p, "\"steps\" is empty");
  std::vector<DemoStep> steps;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const auto& s = j["steps"][i];
    const std::string where = "step " + std::to_string(i + 1);
    if (!s.is_object()) throw InputError(p, where + " is not an object");
    DemoStep d;
    d.title = text(s, "title", where, path, true);
    d.text = text(s, "text", where, path, true);
    d.scene = text(s, "scene", where, path, false);
    for (const char* k : {"parameters", "layers"})
      if (s.contains(k) && !s[k].is_object())
        throw InputError(p, where + ": \"" + k + "\" must be an object");
    if (s.contains("parameters")) d.parameters = s["parameters"];
    if (s.contains("layers")) d.layers = s["layers"];
    if (s.contains("polygon")) d.polygon = pointList(s["polygon"], where + ": \"polygon\"", path);
    if (!d.polygon.empty() && d.polygon.size() < 3)
      throw InputError(p, where + ": \"polygon\" needs >= 3 vertices");
    if (s.contains("points")) d.points = pointList(s["points"], where + ": \"points\"", path);
    if (s.contains("points") && d.points.size() != 2)
      throw InputError(p, where + ": \"points\" needs exactly 2");
    if (s.contains("show")) {
      if (!s["show"].is_array()) throw InputError(p, where + ": \"show\" must be an array of dock names");
      for (const auto& v : s["show"]) {
        if (!v.is_string()) throw InputError(p, where + ": \"show\" must be an array of dock names");
        d.show << QString::fromStdString(v.get<std::string>());
      }
    }
    steps.push_back(std::move(d));
  }
  return steps;
}

std::vector<DemoStep> loadDemoSteps(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw InputError(path.toStdString(), "cannot read the guided demo steps");
  const QByteArray bytes = f.readAll();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(bytes.constData(), bytes.constData() + bytes.size());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.toStdString(), std::string("malformed JSON: ") + e.what());
  }
  return parseDemoSteps(j, path);
}

QString defaultDemoPath() {
  const QString env = qEnvironmentVariable("GW_GUIDED_DEMO");
  if (!env.isEmpty()) return env;
  const QString src = QString::fromStdString(gw::resourcesDir()) + "/guided_demo.json";
  return QFile::exists(src) ? src : QStringLiteral(":/gw/guided_demo.json");
}

GuidedDemoDialog::GuidedDemoDialog(Session* session, std::vector<DemoStep> steps,
                                   std::function<void(const QString&)> raise_dock, QWidget* parent)
    : QDialog(parent), session_(session), steps_(std::move(steps)), raise_dock_(std::move(raise_dock)) {
  setWindowTitle(tr("Guided demo: grasp-stability criteria"));
  setModal(false);
  auto* lay = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setObjectName("demoTitle");
  text_ = new QTextBrowser(this);
  text_->setOpenExternalLinks(false);
  auto* buttons = new QHBoxLayout;
  back_ = new QPushButton(tr("< Back"), this);
  next_ = new QPushButton(tr("Next >"), this);
  auto* close = new QPushButton(tr("Close"), this);
  buttons->addWidget(back_);
  buttons->addStretch(1);
  buttons->addWidget(close);
  buttons->addWidget(next_);
  lay->addWidget(title_);
  lay->addWidget(text_, 1);
  lay->addLayout(buttons);
  resize(420, 380);
  connect(back_, &QPushButton::clicked, this, [this] { goTo(index_ - 1); });
  connect(next_, &QPushButton::clicked, this, [this] { goTo(index_ + 1); });
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  // Points given in pixels are placed once the step's object exists (a scene opens asynchronously).
  connect(session_->teaching(), &TeachingModel::objectChanged, this, [this] {
    if (points_pending_ && index_ >= 0) placePoints(steps_[static_cast<std::size_t>(index_)]);
  });
  goTo(0);
}

void GuidedDemoDialog::goTo(int index) {
  if (index < 0 || index >= stepCount()) return;
  index_ = index;
  const DemoStep& s = steps_[static_cast<std::size_t>(index)];
  title_->setText(
      tr("<b>Step %1 of %2: %3</b>").arg(index + 1).arg(stepCount()).arg(s.title.toHtmlEscaped()));
  text_->setHtml(s.text);
  back_->setEnabled(index > 0);
  next_->setEnabled(index + 1 < stepCount());
  apply(s);
}

void GuidedDemoDialog::apply(const DemoStep& s) {
  if (!s.scene.isEmpty()) {
    const QString path =
        QDir::isAbsolutePath(s.scene) ? s.scene : QString::fromStdString(gw::samplesDir()) + "/" + s.scene;
    if (session_->source().path != path) session_->openSource(SourceSpec::guess(path));
  }
  for (const auto& [k, v] : s.parameters.items()) {
    ParamValue value;
    if (v.is_boolean())
      value = v.get<bool>();
    else if (v.is_number_integer())
      value = v.get<std::int64_t>();
    else if (v.is_number())
      value = v.get<double>();
    else
      value = v.is_string() ? v.get<std::string>() : v.dump();
    session_->editParameter(QString::fromStdString(k), value);
  }
  if (!s.layers.empty()) session_->restorePanelStates(s.layers);
  if (!s.polygon.empty())
    session_->teaching()->setPolygon(s.polygon);
  else if (!s.scene.isEmpty())
    session_->teaching()->clearPolygon();
  points_pending_ = !s.points.empty();
  placePoints(s);
  if (raise_dock_)
    for (const QString& d : s.show) raise_dock_(d);
}

void GuidedDemoDialog::placePoints(const DemoStep& s) {
  const auto obj = session_->teaching()->object();
  if (s.points.size() != 2 || !obj) return;
  session_->teaching()->setPoints(nearestContourPoint(*obj, s.points[0]),
                                  nearestContourPoint(*obj, s.points[1]));
}

}  // namespace gw::app
