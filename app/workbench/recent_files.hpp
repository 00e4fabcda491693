#pragma once
// The recently opened files and sources (File > Recent), newest first, kept in
// QSettings under "recent": at most `max` entries, each once (absolute paths;
// "camera:N" as is).
#include <QObject>
#include <QStringList>

namespace gw::app {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  explicit RecentFiles(int max = 10, QObject* parent = nullptr);
  QStringList list() const;
  void add(const QString& path);  ///< moves it to the front; emits changed()
  void clear();

 signals:
  void changed();

 private:
  int max_;
};

}  // namespace gw::app
