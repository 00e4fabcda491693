#include "recent_files.hpp"

#include <QFileInfo>
#include <QSettings>

namespace gw::app {

RecentFiles::RecentFiles(int max, QObject* parent) : QObject(parent), max_(std::max(1, max)) {}

QStringList RecentFiles::list() const { return QSettings().value("recent").toStringList(); }

void RecentFiles::add(const QString& path) {
  QStringList l = list();
  const QString abs = path.startsWith("camera:") ? path : QFileInfo(path).absoluteFilePath();
  l.removeAll(abs);
  l.prepend(abs);
  while (l.size() > max_) l.removeLast();
  QSettings().setValue("recent", l);
  emit changed();
}

void RecentFiles::clear() {
  QSettings().remove("recent");
  emit changed();
}

}  // namespace gw::app
