#include "widgets/image_panel.hpp"

#include <QAction>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace gw::widgets {

ImagePanel::ImagePanel(const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* bar = new QToolBar(this);
  bar->setIconSize(QSize(16, 16));
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);

  auto* layers_btn = new QToolButton(bar);
  layers_btn->setText(tr("Layers"));
  layers_btn->setPopupMode(QToolButton::InstantPopup);
  layers_menu_ = new QMenu(layers_btn);
  layers_btn->setMenu(layers_menu_);
  bar->addWidget(layers_btn);

  view_ = new ImageView(this);
  for (const LayerInfo& l : standardLayers()) {
    QAction* a = layers_menu_->addAction(tr(l.title));
    a->setCheckable(true);
    a->setChecked(l.default_visible);
    a->setObjectName(QString::fromLatin1(l.id));
    const QString id = QString::fromLatin1(l.id);
    connect(a, &QAction::toggled, view_, [this, id](bool on) { view_->setLayerVisible(id, on); });
  }
  bar->addAction(tr("Fit"), view_, &ImageView::fitToWindow)->setObjectName("imageFit");
  bar->addAction(tr("1:1"), this, [this]() { view_->setView(1.0, QPointF(0, 0)); })
      ->setObjectName("imageOneToOne");
  bar->addAction(tr("Export PNG..."), this,
                 [this]() {
                   const QString path = QFileDialog::getSaveFileName(
                       this, tr("Export image with overlays"), title_ + ".png", tr("PNG image (*.png)"));
                   if (!path.isEmpty()) exportPng(path);
                 })
      ->setObjectName("imageExportPng");
  caption_ = new QLabel(bar);
  caption_->setContentsMargins(8, 0, 4, 0);
  caption_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // never widens the window
  bar->addWidget(caption_);
  layout->addWidget(bar);
  layout->addWidget(view_, 1);
  readout_ = new QLabel(this);
  readout_->setContentsMargins(4, 1, 4, 1);
  readout_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  readout_->setText(" ");
  layout->addWidget(readout_);
  connect(view_, &ImageView::pixelHovered, this, [this](QPointF p, int v) {
    if (v < 0)
      readout_->setText(" ");
    else
      readout_->setText(
          tr("%1  u %2  v %3  gray %4").arg(title_).arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(v));
  });
}

void ImagePanel::setCaption(const QString& text) { caption_->setText(text); }
QString ImagePanel::caption() const { return caption_->text(); }

nlohmann::json ImagePanel::saveState() const {
  nlohmann::json layers = nlohmann::json::object();
  for (QAction* a : layers_menu_->actions()) layers[a->objectName().toStdString()] = a->isChecked();
  return {{"layers", layers},
          {"fit", view_->fitting()},
          {"zoom", view_->zoom()},
          {"offset", {view_->offset().x(), view_->offset().y()}}};
}

void ImagePanel::restoreState(const nlohmann::json& j) {
  if (!j.is_object()) return;
  if (auto it = j.find("layers"); it != j.end() && it->is_object()) {
    for (QAction* a : layers_menu_->actions()) {
      auto v = it->find(a->objectName().toStdString());
      if (v != it->end() && v->is_boolean()) a->setChecked(v->get<bool>());
    }
    for (const LegacyLayerId& l : legacyLayerIds()) {
      auto v = it->find(l.old_id);
      if (v == it->end() || !v->is_boolean() || it->contains(l.id)) continue;
      for (QAction* a : layers_menu_->actions())
        if (a->objectName() == QLatin1String(l.id)) a->setChecked(v->get<bool>());
    }
  }
  if (j.value("fit", true)) {
    view_->fitToWindow();
  } else if (j.contains("zoom") && j.contains("offset") && j["offset"].is_array() &&
             j["offset"].size() == 2) {
    view_->setView(j.value("zoom", 1.0), QPointF(j["offset"][0].get<double>(), j["offset"][1].get<double>()));
  }
}

bool ImagePanel::exportPng(const QString& path) const { return view_->renderComposite().save(path, "PNG"); }

}  // namespace gw::widgets
