#pragma once
// The table of the workbench's docks: one row per dock, in the order MainWindow builds them,
// places them in the default layout and lists them in the View menu. A row gives the dock's
// id (dock_ids.hpp), where it goes in the default layout (relative to an earlier row), whether
// its form scrolls, whether it is the tab shown in its group, and its factory. Adding a dock:
// its file (a SessionDock), its id in dock_ids.hpp and its row in dock_registry.cpp.
#include <span>

#include "docks.hpp"

namespace gw::app {

/// Where a dock goes in the default layout.
enum class DockPlace {
  Area,   ///< added to DockRow::area
  Right,  ///< split beside DockRow::of (horizontally)
  Below,  ///< split under DockRow::of (vertically)
  Tab,    ///< tabbed with DockRow::of
};

struct DockRow {
  const char* id;  ///< object name (dock_ids.hpp)
  DockPlace place;
  const char* of;                  ///< id of an earlier row (Right, Below, Tab); nullptr for Area
  Qt::DockWidgetArea area;         ///< Area only
  bool scrolls;                    ///< a form: inside a QScrollArea rather than widening the window
  bool raised;                     ///< the tab shown in its group in the default layout
  SessionDock* (*make)(QWidget*);  ///< a new dock, parent = the main window
};

/// Every dock, in layout order: a row's `of` names an earlier row.
std::span<const DockRow> dockRows();

/// The View-menu action of a dock: "action" + its id with a capital + "View"
/// (e.g. actionExecutionView).
QString dockViewActionId(const char* dock_id);

}  // namespace gw::app
