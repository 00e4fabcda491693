#pragma once
// Export of any QCustomPlot to PNG or PDF: a context menu on the plot and a
// helper used by File > Export.
#include <QString>

class QCustomPlot;

namespace gw::widgets {

/// Adds "Export PNG..." / "Export PDF..." to the plot's context menu.
void addPlotExportMenu(QCustomPlot* plot, const QString& base_name);
/// Writes the plot; the format follows the extension (.pdf, else PNG). Returns success.
bool exportPlot(QCustomPlot* plot, const QString& path);

}  // namespace gw::widgets
