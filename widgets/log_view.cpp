#include "widgets/log_view.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTextBlock>
#include <QTextCursor>

namespace gw::widgets {

LogView::LogView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout;
  level_ = new QComboBox(this);
  level_->addItems({tr("All"), tr("Warnings and errors"), tr("Errors")});
  level_->setObjectName("logLevel");
  auto* clear_btn = new QPushButton(tr("Clear"), this);
  top->addWidget(level_);
  top->addStretch(1);
  top->addWidget(clear_btn);
  layout->addLayout(top);
  text_ = new QPlainTextEdit(this);
  text_->setReadOnly(true);
  text_->setMaximumBlockCount(static_cast<int>(kMaxEntries));
  text_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono("monospace");
  mono.setStyleHint(QFont::TypeWriter);
  text_->setFont(mono);
  layout->addWidget(text_, 1);
  connect(clear_btn, &QPushButton::clicked, this, &LogView::clear);
  connect(level_, &QComboBox::currentIndexChanged, this, [this](int) { rebuild(); });
}

QString LogView::format(const Entry& e) const {
  static const char* names[] = {"info ", "WARN ", "ERROR"};
  static const char* colors[] = {"#404040", "#b06000", "#c00000"};
  QString line = QStringLiteral("%1 %2 %3")
                     .arg(e.time, QLatin1String(names[static_cast<int>(e.level)]), e.message.toHtmlEscaped());
  if (e.repeats > 1) line += QStringLiteral("  (x%1)").arg(e.repeats);
  return QStringLiteral("<span style=\"color:%1\">%2</span>")
      .arg(QLatin1String(colors[static_cast<int>(e.level)]), line);
}

void LogView::append(LogLevel level, const QString& message) {
  const bool shown = static_cast<int>(level) >= level_->currentIndex();
  if (!entries_.empty() && entries_.back().message == message && entries_.back().level == level) {
    Entry& e = entries_.back();
    ++e.repeats;
    e.time = QTime::currentTime().toString("HH:mm:ss.zzz");
    if (shown) {  // rewrite the last line in place
      QTextCursor c(text_->document()->lastBlock());
      c.select(QTextCursor::BlockUnderCursor);
      c.removeSelectedText();
      text_->appendHtml(format(e));
    }
    return;
  }
  entries_.push_back({QTime::currentTime().toString("HH:mm:ss.zzz"), level, message, 1});
  if (entries_.size() > kMaxEntries) entries_.erase(entries_.begin(), entries_.begin() + kMaxEntries / 10);
  if (shown) text_->appendHtml(format(entries_.back()));
}

void LogView::rebuild() {
  text_->clear();
  for (const Entry& e : entries_)
    if (static_cast<int>(e.level) >= level_->currentIndex()) text_->appendHtml(format(e));
}

void LogView::clear() {
  entries_.clear();
  text_->clear();
}

int LogView::lineCount() const { return static_cast<int>(entries_.size()); }
QString LogView::text() const { return text_->toPlainText(); }

}  // namespace gw::widgets
