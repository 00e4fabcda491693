#pragma once
// An image viewer dock content: toolbar (overlay layers menu, fit, 1:1,
// export PNG), the ImageView canvas and a readout line (pixel position, gray
// value, and a caption such as the threshold or the frame status).
#include <QWidget>
#include <nlohmann/json.hpp>

#include "widgets/image_view.hpp"

class QLabel;
class QMenu;

namespace gw::widgets {

class ImagePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ImagePanel(const QString& title, QWidget* parent = nullptr);
  ImageView* view() const { return view_; }
  void setCaption(const QString& text);
  QString caption() const;
  QMenu* layersMenu() const { return layers_menu_; }

  nlohmann::json saveState() const;  ///< {"layers": {id: bool}, "fit", "zoom", "offset"}
  void restoreState(const nlohmann::json& j);
  bool exportPng(const QString& path) const;  ///< the image with visible overlays

 signals:
  void exportRequested();

 private:
  ImageView* view_ = nullptr;
  QLabel* readout_ = nullptr;
  QLabel* caption_ = nullptr;
  QMenu* layers_menu_ = nullptr;
  QString title_;
};

}  // namespace gw::widgets
