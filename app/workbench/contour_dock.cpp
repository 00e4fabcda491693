#include "contour_dock.hpp"
#include "dock_ids.hpp"

#include <qcustomplot.h>

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include "pipeline/contour_representation.hpp"
#include "widgets/contour_viewer.hpp"
#include "widgets/parameter_panel.hpp"

namespace gw::app {
namespace {

QString polygonText(const QString& what, const PolygonApprox& a) {
  QString s = QObject::tr("%1: n_d %2 of %3 · E2 %4 px² · E∞ %5 px · Eo %6")
                  .arg(what)
                  .arg(a.errors.n_d)
                  .arg(a.errors.n_points)
                  .arg(a.errors.e2_px2, 0, 'f', 2)
                  .arg(a.errors.einf_px, 0, 'f', 2)
                  .arg(a.errors.eo, 0, 'g', 4);
  if (a.method == "ga")
    s += QObject::tr(" · %1 generations (%2)").arg(a.generations).arg(QString::fromStdString(a.stop_reason));
  if (a.method == "optimal")
    s += a.exact ? QObject::tr(" · exact (every start vertex)")
                 : QObject::tr(
                       " · APPROXIMATE: best of %1 start vertices of %2 (exact DP per start; "
                       "every start only up to %3 points)")
                       .arg(a.starts_tried)
                       .arg(a.errors.n_points)
                       .arg(kDockOptimalExactLimit);
  return s + QObject::tr(" · %1 ms").arg(a.time_ms, 0, 'f', 0);
}

QString splineText(const QString& what, const BSplineFitResult& r, double accuracy_px) {
  return QObject::tr(
             "%1: %2 control points (initial %3) · achieved %4 px (E = %5 px, %6) · %7 iterations · %8 ms")
      .arg(what)
      .arg(r.spline.spans())
      .arg(r.initial.spans())
      .arg(r.achieved_accuracy_px, 0, 'f', 2)
      .arg(accuracy_px)
      .arg(r.converged ? QObject::tr("met")
                       : QObject::tr("NOT met: %1").arg(QString::fromStdString(r.stop_reason)))
      .arg(r.iterations)
      .arg(r.time_ms, 0, 'f', 0);
}

}  // namespace

ContourDock::ContourDock(QWidget* parent)
    : SessionDock(tr("Contour"), dock_id::kContour, parent),
      method_(new QComboBox),
      coords_(new QComboBox),
      errors_(new QLabel),
      viewer_(new widgets::ContourViewer),
      plot_(new QCustomPlot),
      panel_(new widgets::ParameterPanel),
      split_(new QSplitter(Qt::Horizontal, this)),
      right_(new QSplitter(Qt::Vertical)) {
  method_->setObjectName("contour_method");
  for (const auto& e : kContourMethodTable.entries) method_->addItem(QString::fromLatin1(e.name));
  coords_->setObjectName("contour_coordinates");
  coords_->addItems({tr("image"), tr("object-centred")});
  errors_->setObjectName("contour_errors");
  errors_->setWordWrap(true);
  errors_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  plot_->setObjectName("contour_fitness");
  plot_->setMinimumHeight(120);
  for (QColor c : {QColor(200, 0, 120), QColor(90, 90, 90)}) plot_->addGraph()->setPen(QPen(c, 1.5));
  plot_->graph(0)->setName(tr("best"));
  plot_->graph(1)->setName(tr("mean"));
  plot_->legend->setVisible(true);
  plot_->xAxis->setLabel(tr("generation"));
  plot_->yAxis->setLabel(tr("evaluation (GA)"));
  plot_->yAxis->setScaleType(QCPAxis::stLogarithmic);
  plot_->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));

  auto* controls = new QWidget;
  auto* form = new QFormLayout;
  form->addRow(tr("Representation"), method_);
  form->addRow(tr("Coordinates"), coords_);
  auto* col = new QVBoxLayout(controls);
  col->setContentsMargins(2, 2, 2, 2);
  col->addLayout(form);
  col->addWidget(errors_);
  col->addWidget(panel_, 1);
  right_->addWidget(viewer_);
  right_->addWidget(plot_);
  right_->setStretchFactor(0, 3);
  right_->setStretchFactor(1, 1);
  split_->addWidget(controls);
  split_->addWidget(right_);
  split_->setStretchFactor(1, 1);
  setWidget(split_);
  connect(coords_, &QComboBox::currentIndexChanged, this, [this](int i) {
    viewer_->setCoordinates(i == 1 ? widgets::ContourViewer::Coordinates::Object
                                   : widgets::ContourViewer::Coordinates::Image);
  });
}

void ContourDock::setSession(Session* s) {
  session_ = s;
  std::vector<ParamSpec> own;
  for (const ParamSpec& p : s->parameters().specs())
    if (p.group == dock_id::kContour) own.push_back(p);
  panel_->setParameters(ParameterSet(own));
  panel_->setValues(s->parameters());
  connect(panel_, &widgets::ParameterPanel::valueEdited, s,
          [s](const QString& n, const ParamValue& v) { s->editParameter(n, v); });
  connect(panel_, &widgets::ParameterPanel::resetRequested, s,
          [s](const QString& n) { s->resetParameter(n); });
  connect(method_, &QComboBox::activated, s, [this](int) {
    session_->editParameter("contour_representation", method_->currentText().toStdString());
  });
  connect(s, &Session::parametersChanged, this, [this] { refresh(); });
  connect(s->playback(), &PlaybackController::frameChanged, this, [this] { refresh(); });
  connect(s->engine(), &EngineClient::contourProgress, this,
          [this](int contour, const QVector<double>& best, const QVector<double>& mean) {
            if (contour == 0) showFitness(best, mean);
          });
  connect(viewer_, &widgets::ContourViewer::pointHovered, s, [s](int c, int i) {
    if (c >= 0) s->setHighlightedPoint(c, i);
  });
  s->registerPanelState(
      dock_id::kContour, [this] { return saveState(); },
      [this](const nlohmann::json& j) { restoreState(j); });
  refresh();
}

void ContourDock::refresh() {
  if (!session_) return;
  panel_->setValues(session_->parameters());
  {
    const QSignalBlocker block(method_);
    method_->setCurrentText(
        QString::fromStdString(session_->parameters().getString("contour_representation")));
  }
  const FramePtr f = session_->playback()->currentFrame();
  viewer_->setFrame(f);
  if (f) showResult(*f);
}

void ContourDock::showResult(const FrameResult& f) {
  const ContourRepresentationResult& r = f.contour;
  QStringList lines;
  if (r.method == ContourMethod::None) lines << tr("no representation: choose one above");
  const double accuracy = session_->parameters().getDouble("spline_accuracy_px");
  for (const ContourShape& s : r.contours) {
    const QString what = s.contour == 0 ? tr("external") : tr("hole %1").arg(s.contour);
    if (!s.error.empty()) lines << tr("%1: %2").arg(what, QString::fromStdString(s.error));
    if (s.polygon) lines << polygonText(what, *s.polygon);
    if (s.spline) lines << splineText(what, *s.spline, accuracy);
  }
  if (r.method != ContourMethod::None && r.contours.empty()) lines << tr("no selected object");
  if (r.reused) lines << tr("(same contour and parameters as before: not recomputed)");
  errors_->setText(lines.join('\n'));
  QVector<double> best, mean;
  if (!r.contours.empty() && r.contours.front().polygon && r.contours.front().polygon->method == "ga")
    for (const GaGeneration& g : r.contours.front().polygon->history) best << g.best, mean << g.mean;
  showFitness(best, mean);
}

void ContourDock::showFitness(const QVector<double>& best, const QVector<double>& mean) {
  QVector<double> x(best.size());
  for (qsizetype i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i);
  plot_->graph(0)->setData(x, best, true);
  plot_->graph(1)->setData(x, mean, true);
  plot_->rescaleAxes();
  const QCPRange y = plot_->yAxis->range();  // a margin: a flat best curve must not sit on the axis
  if (y.lower > 0) plot_->yAxis->setRange(y.lower / 1.5, y.upper * 1.5);
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

nlohmann::json ContourDock::saveState() const {
  return {{"coordinates", coords_->currentIndex() == 1 ? "object" : "image"},
          {"splitter", split_->saveState().toBase64().toStdString()},
          {"right_splitter", right_->saveState().toBase64().toStdString()},
          {"fit", viewer_->view()->fitting()},
          {"zoom", viewer_->view()->zoom()},
          {"offset", {viewer_->view()->offset().x(), viewer_->view()->offset().y()}}};
}

void ContourDock::restoreState(const nlohmann::json& j) {
  if (!j.is_object()) return;
  if (j.contains("coordinates") && j["coordinates"].is_string())
    coords_->setCurrentIndex(j["coordinates"].get<std::string>() == "object" ? 1 : 0);
  for (auto [key, s] : {std::pair{"splitter", split_}, std::pair{"right_splitter", right_}})
    if (j.contains(key) && j[key].is_string())
      s->restoreState(QByteArray::fromBase64(QByteArray::fromStdString(j[key].get<std::string>())));
  if (!j.contains("fit") || !j["fit"].is_boolean() || j["fit"].get<bool>()) {
    viewer_->view()->fitToWindow();
  } else if (j.contains("zoom") && j["zoom"].is_number() && j.contains("offset") && j["offset"].is_array() &&
             j["offset"].size() == 2) {
    viewer_->view()->setView(j["zoom"].get<double>(),
                             QPointF(j["offset"][0].get<double>(), j["offset"][1].get<double>()));
  }
}

}  // namespace gw::app
