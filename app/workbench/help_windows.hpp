#pragma once
// The Help menu's windows: the user guide (docs/user-guide.md bundled as a Qt resource and
// read offline by QTextBrowser's Markdown support, screenshots included), the keyboard
// shortcuts (generated from the window's actions, never a hand list) and About (version,
// the dependencies with their versions and licences). Each is a non-modal dialog deleted on
// close, with an object name the tests and `--trigger` find it by.
#include <QString>
#include <vector>

class QDialog;
class QWidget;

namespace gw::app {

/// Resource path of the bundled user guide (resources/resources.qrc).
inline constexpr const char* kUserGuideResource = ":/gw/docs/user-guide.md";

/// Help > User guide: dialog "userGuide" holding a QTextBrowser ("userGuideText") on
/// kUserGuideResource; images wider than the view are drawn at the view's width.
QDialog* openUserGuide(QWidget* parent);

/// One action with a keyboard shortcut.
struct ShortcutRow {
  QString menu;    ///< menu path, e.g. "File" or "File > Recent"; empty when in no menu
  QString action;  ///< the action's text without '&' and "..."
  QString keys;    ///< its shortcuts, portable text ("Ctrl+L"), ", "-separated
  QString id;      ///< its object name (empty when it has none)
};

/// Every action under `root` (its menus first, in menu order, then the other actions) that has
/// a shortcut; one row per action.
std::vector<ShortcutRow> shortcutRows(const QWidget* root);

/// Help > Keyboard shortcuts: dialog "shortcutList" with a table ("shortcutTable") of
/// shortcutRows(root).
QDialog* openShortcutList(QWidget* root);

/// The About text (rich text): application name and version, Qt's run-time version, and each
/// dependency with its version where the build knows it and its licence.
QString aboutText();

/// Help > About Grasp Workbench: dialog "aboutDialog" showing aboutText().
QDialog* openAbout(QWidget* parent);

}  // namespace gw::app
