#include "widgets/plot_export.hpp"

#include <qcustomplot.h>
#include <QFileDialog>
#include <QMenu>

namespace gw::widgets {

bool exportPlot(QCustomPlot* plot, const QString& path) {
  if (path.endsWith(".pdf", Qt::CaseInsensitive)) return plot->savePdf(path);
  return plot->savePng(path, 0, 0, 2.0);
}

void addPlotExportMenu(QCustomPlot* plot, const QString& base_name) {
  plot->setContextMenuPolicy(Qt::CustomContextMenu);
  QObject::connect(plot, &QWidget::customContextMenuRequested, plot, [plot, base_name](const QPoint& pos) {
    QMenu menu(plot);
    menu.addAction(QObject::tr("Export PNG..."), plot, [plot, base_name]() {
      const QString p =
          QFileDialog::getSaveFileName(plot, QObject::tr("Export plot"), base_name + ".png", "PNG (*.png)");
      if (!p.isEmpty()) exportPlot(plot, p);
    });
    menu.addAction(QObject::tr("Export PDF..."), plot, [plot, base_name]() {
      const QString p =
          QFileDialog::getSaveFileName(plot, QObject::tr("Export plot"), base_name + ".pdf", "PDF (*.pdf)");
      if (!p.isEmpty()) exportPlot(plot, p);
    });
    menu.addAction(QObject::tr("Reset view"), plot, [plot]() {
      plot->rescaleAxes();
      plot->replot();
    });
    menu.exec(plot->mapToGlobal(pos));
  });
}

}  // namespace gw::widgets
