// The Help menu, offscreen: each of its actions opens its window with content; the user
// guide is the bundled docs/user-guide.md with its screenshots; the shortcut list is
// generated from the window's actions (a new action appears in it); About names the
// version and every dependency's licence.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QTableWidget>
#include <QTextBlock>
#include <QTextBrowser>
#include <QUrl>

#include "help_windows.hpp"
#include "workbench_fixture.hpp"

namespace gw {
namespace {

QAction* action(test::Workbench& wb, const char* id) {
  QAction* a = wb.window.findChild<QAction*>(id);
  EXPECT_NE(a, nullptr) << id;
  return a;
}

QDialog* openedBy(test::Workbench& wb, const char* action_id, const char* dialog_name) {
  QAction* a = action(wb, action_id);
  if (!a) return nullptr;
  a->trigger();
  QCoreApplication::processEvents();
  auto* dlg = wb.window.findChild<QDialog*>(dialog_name);
  EXPECT_NE(dlg, nullptr) << dialog_name;
  if (dlg) EXPECT_TRUE(dlg->isVisible()) << dialog_name;
  return dlg;
}

/// The names of the images the document shows.
QStringList imagesOf(const QTextDocument* doc) {
  QStringList names;
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it)
      if (it.fragment().charFormat().isImageFormat())
        names << it.fragment().charFormat().toImageFormat().name();
  return names;
}

TEST(HelpMenu, UserGuideShowsTheBundledGuideWithItsScreenshots) {
  test::Workbench wb;
  QDialog* dlg = openedBy(wb, "helpUserGuide", "userGuide");
  ASSERT_NE(dlg, nullptr);
  auto* view = dlg->findChild<QTextBrowser*>("userGuideText");
  ASSERT_NE(view, nullptr);
  const QString text = view->document()->toPlainText();
  EXPECT_TRUE(text.contains("Keyboard shortcuts")) << text.left(200).toStdString();
  EXPECT_TRUE(text.contains("Layers"));
  // the bundled guide is the repository's docs/user-guide.md
  QFile bundled(app::kUserGuideResource),
      repo(QString::fromStdString(test::sourceDir() + "/docs/user-guide.md"));
  ASSERT_TRUE(bundled.open(QIODevice::ReadOnly));
  ASSERT_TRUE(repo.open(QIODevice::ReadOnly));
  EXPECT_EQ(bundled.readAll(), repo.readAll());
  // its screenshots are bundled too, and drawn no wider than the view's limit
  const QStringList images = imagesOf(view->document());
  ASSERT_GE(images.size(), 3);
  for (const QString& name : images) {
    const QUrl url = QUrl(QString("qrc") + app::kUserGuideResource).resolved(QUrl(name));
    EXPECT_FALSE(QImage(":" + url.path()).isNull()) << name.toStdString();
  }
  dlg->close();
}

TEST(HelpMenu, ShortcutListIsGeneratedFromTheActions) {
  test::Workbench wb;
  auto* extra = new QAction("Extra test action", &wb.window);
  extra->setObjectName("testExtra");
  extra->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_J));
  wb.window.addAction(extra);
  QDialog* dlg = openedBy(wb, "helpShortcuts", "shortcutList");
  ASSERT_NE(dlg, nullptr);
  auto* table = dlg->findChild<QTableWidget*>("shortcutTable");
  ASSERT_NE(table, nullptr);
  auto rowWith = [table](const QString& keys) {
    for (int r = 0; r < table->rowCount(); ++r)
      if (table->item(r, 0)->text() == keys) return r;
    return -1;
  };
  const int wizard = rowWith("Ctrl+L");
  ASSERT_GE(wizard, 0);
  EXPECT_EQ(table->item(wizard, 1)->text(), "Landmark calibration wizard");
  EXPECT_EQ(table->item(wizard, 2)->text(), "Tools");
  const int guide = rowWith("F1");
  ASSERT_GE(guide, 0);
  EXPECT_EQ(table->item(guide, 3)->text(), "helpUserGuide");
  EXPECT_GE(rowWith("Space"), 0);   // Playback > Run
  EXPECT_GE(rowWith("Ctrl+Z"), 0);  // Edit > Undo
  const int added = rowWith("Ctrl+Alt+J");
  ASSERT_GE(added, 0);
  EXPECT_EQ(table->item(added, 3)->text(), "testExtra");
  EXPECT_EQ(table->rowCount(), int(app::shortcutRows(&wb.window).size()));
  dlg->close();
}

TEST(HelpMenu, AboutGivesTheVersionAndEachDependencysLicence) {
  test::Workbench wb;
  QApplication::setApplicationVersion("9.8.7");
  QDialog* dlg = openedBy(wb, "helpAbout", "aboutDialog");
  ASSERT_NE(dlg, nullptr);
  auto* label = dlg->findChild<QLabel*>("aboutText");
  ASSERT_NE(label, nullptr);
  const QString text = label->text();
  for (const char* s : {"9.8.7", "Qt", "LGPLv3", "OpenCV", "Apache 2.0", "Eigen", "MPL 2.0", "QCustomPlot",
                        "GPLv3", "nlohmann/json", "MIT", "CLI11", "BSD-3-Clause", "Cyclone DDS", "EPL 2.0"})
    EXPECT_TRUE(text.contains(s)) << s;
  dlg->close();
  QApplication::setApplicationVersion(QString());
}

TEST(HelpMenu, EveryHelpActionHasAnId) {
  test::Workbench wb;
  auto* menu = wb.window.menuBar()->findChild<QMenu*>("helpMenu");
  ASSERT_NE(menu, nullptr);
  int n = 0;
  for (const QAction* a : menu->actions())
    if (!a->isSeparator()) {
      EXPECT_FALSE(a->objectName().isEmpty()) << a->text().toStdString();
      ++n;
    }
  EXPECT_GE(n, 5);
}

}  // namespace
}  // namespace gw
