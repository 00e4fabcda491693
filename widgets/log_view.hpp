#pragma once
// The log dock's content: time-stamped messages (info / warning / error) from
// the session, the engine and the frame results. Errors never open modal
// dialogs; they land here (and in the status bar). Repeated identical messages
// are folded into one line with a counter so a lost-tracking storm stays readable.
#include <QWidget>

#include "common/log_level.hpp"

class QPlainTextEdit;
class QComboBox;

namespace gw::widgets {

using LogLevel = gw::LogLevel;

class LogView : public QWidget {
  Q_OBJECT
 public:
  explicit LogView(QWidget* parent = nullptr);
  /// Number of lines currently held (folded repeats count once).
  int lineCount() const;
  QString text() const;

 public slots:
  void append(gw::LogLevel level, const QString& message);
  void clear();

 private:
  void rebuild();
  struct Entry {
    QString time;
    LogLevel level;
    QString message;
    int repeats = 1;
  };
  QString format(const Entry& e) const;
  QPlainTextEdit* text_ = nullptr;
  QComboBox* level_ = nullptr;
  std::vector<Entry> entries_;
  static constexpr std::size_t kMaxEntries = 5000;
};

}  // namespace gw::widgets
