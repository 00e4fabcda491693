#include "help_windows.hpp"

#include <QAction>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHeaderView>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QTableWidget>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QVBoxLayout>
#include <utility>

#include "common/install_layout.hpp"

namespace gw::app {

namespace {

QDialog* makeDialog(QWidget* parent, const QString& name, const QString& title, QSize size) {
  auto* dlg = new QDialog(parent);
  dlg->setObjectName(name);
  dlg->setWindowTitle(title);
  dlg->setAttribute(Qt::WA_DeleteOnClose);
  dlg->resize(size);
  new QVBoxLayout(dlg);
  return dlg;
}

void addCloseButton(QDialog* dlg) {
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dlg);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dlg, &QDialog::close);
  dlg->layout()->addWidget(buttons);
}

/// A resource URL ("qrc:/gw/x.png") as a QFile path (":/gw/x.png"); other URLs unchanged.
QString resourcePath(const QUrl& url) { return url.scheme() == "qrc" ? ":" + url.path() : url.toLocalFile(); }

/// Markdown has no image size: screenshots wider than `max_width_px` are drawn at that width
/// (aspect kept), so the guide reads without horizontal scrolling.
void fitImages(QTextDocument* doc, const QUrl& base, int max_width_px) {
  std::vector<std::pair<QTextFragment, QTextImageFormat>> images;
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
    for (auto it = b.begin(); !it.atEnd(); ++it)
      if (it.fragment().isValid() && it.fragment().charFormat().isImageFormat())
        images.emplace_back(it.fragment(), it.fragment().charFormat().toImageFormat());
  QTextCursor cursor(doc);
  for (auto& [fragment, format] : images) {
    const QImage image(resourcePath(base.resolved(QUrl(format.name()))));
    if (image.isNull() || image.width() <= max_width_px) continue;
    format.setWidth(max_width_px);
    format.setHeight(double(image.height()) * max_width_px / image.width());
    cursor.setPosition(fragment.position());
    cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
    cursor.setCharFormat(format);
  }
}

/// Links: bundled pages and anchors in the browser; the web and the other pages of the manual
/// (docs/*.md, beside the resources when installed and in the build tree) in the system's
/// browser or editor.
void followLink(QTextBrowser* view, const QUrl& link) {
  const QUrl url = view->source().resolved(link);
  if (url.scheme() == "qrc" && QFileInfo::exists(resourcePath(url))) {
    view->setSource(url);
  } else if (url.scheme() == "http" || url.scheme() == "https") {
    QDesktopServices::openUrl(url);
  } else {
    const QString file =
        QString::fromStdString(gw::resourcesDir()) + "/../docs/" + QFileInfo(url.path()).fileName();
    if (QFileInfo::exists(file)) QDesktopServices::openUrl(QUrl::fromLocalFile(file));
  }
}

QString cleanText(QString text) {
  text.remove('&');
  if (text.endsWith("...")) text.chop(3);
  return text.trimmed();
}

QString keysOf(const QAction* a) {
  QStringList keys;
  for (const QKeySequence& k : a->shortcuts())
    if (!k.isEmpty()) keys << k.toString(QKeySequence::PortableText);
  return keys.join(", ");
}

void collectMenu(const QMenu* menu, const QString& path, std::vector<ShortcutRow>& rows,
                 QSet<const QAction*>& seen) {
  for (const QAction* a : menu->actions()) {
    if (seen.contains(a)) continue;
    seen.insert(a);
    if (a->menu()) {
      collectMenu(a->menu(), path + " > " + cleanText(a->text()), rows, seen);
    } else if (!a->isSeparator() && !keysOf(a).isEmpty()) {
      rows.push_back({path, cleanText(a->text()), keysOf(a), a->objectName()});
    }
  }
}

}  // namespace

QDialog* openUserGuide(QWidget* parent) {
  QDialog* dlg = makeDialog(parent, "userGuide", QObject::tr("Grasp Workbench user guide"), {980, 720});
  auto* view = new QTextBrowser(dlg);
  view->setObjectName("userGuideText");
  view->setOpenLinks(false);
  const QUrl source(QString("qrc") + kUserGuideResource);
  view->setSource(source, QTextDocument::MarkdownResource);
  fitImages(view->document(), source, 900);
  QObject::connect(view, &QTextBrowser::anchorClicked, view, [view](const QUrl& u) { followLink(view, u); });
  dlg->layout()->addWidget(view);
  addCloseButton(dlg);
  dlg->show();
  return dlg;
}

std::vector<ShortcutRow> shortcutRows(const QWidget* root) {
  std::vector<ShortcutRow> rows;
  QSet<const QAction*> seen;
  if (const auto* bar = root->findChild<QMenuBar*>())
    for (const QAction* a : bar->actions())
      if (a->menu()) collectMenu(a->menu(), cleanText(a->text()), rows, seen);
  for (const QAction* a : root->findChildren<QAction*>()) {
    if (seen.contains(a) || a->isSeparator() || keysOf(a).isEmpty()) continue;
    seen.insert(a);
    rows.push_back({QString(), cleanText(a->text()), keysOf(a), a->objectName()});
  }
  return rows;
}

QDialog* openShortcutList(QWidget* root) {
  QDialog* dlg = makeDialog(root, "shortcutList", QObject::tr("Keyboard shortcuts"), {640, 560});
  const std::vector<ShortcutRow> rows = shortcutRows(root);
  auto* table = new QTableWidget(int(rows.size()), 4, dlg);
  table->setObjectName("shortcutTable");
  table->setHorizontalHeaderLabels(
      {QObject::tr("Shortcut"), QObject::tr("Action"), QObject::tr("Menu"), QObject::tr("Action id")});
  for (int r = 0; r < int(rows.size()); ++r) {
    const ShortcutRow& row = rows[size_t(r)];
    const QString cells[] = {row.keys, row.action, row.menu, row.id};
    for (int c = 0; c < 4; ++c) table->setItem(r, c, new QTableWidgetItem(cells[c]));
  }
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setStretchLastSection(true);
  table->resizeColumnsToContents();
  dlg->layout()->addWidget(table);
  addCloseButton(dlg);
  dlg->show();
  return dlg;
}

}  // namespace gw::app
