#include "widgets/tracking_view.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace gw::widgets {

namespace {
QString px(const cv::Point2d& p) {
  return QStringLiteral("(%1, %2)").arg(p.x, 0, 'f', 1).arg(p.y, 0, 'f', 1);
}
}  // namespace

QString translationSummary(const TranslationDiagnostics& d) {
  if (d.method.empty()) return {};
  const QString m = QString::fromStdString(d.method);
  if (d.method == "moments")
    return QStringLiteral("%1: rotation %2 deg, scale %3, %4")
        .arg(m)
        .arg(d.rotation_deg, 0, 'f', 1)
        .arg(d.scale, 0, 'f', 3)
        .arg(d.axis_ambiguous ? QStringLiteral("axis direction ambiguous (both tried)")
                              : QStringLiteral("axis direction resolved"));
  if (d.method.rfind("homography", 0) == 0)
    return QStringLiteral("%1: %2 correspondences, %3 inliers, fit error %4 px%5")
        .arg(m)
        .arg(d.correspondences.size())
        .arg(d.inliers)
        .arg(d.fit_error_px, 0, 'f', 2)
        .arg(d.has_homography ? QString() : QStringLiteral(", no homography"));
  return m;
}

TrackingView::TrackingView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  details_ = new QLabel(this);
  details_->setWordWrap(true);
  details_->setTextFormat(Qt::RichText);
  details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(details_);
  window_ = new QTableWidget(0, 7, this);
  window_->setHorizontalHeaderLabels({tr("id"), tr("found at frame"), tr("last applied"),
                                      tr("failed criteria"), tr("p1 (px)"), tr("p2 (px)"), tr("applied")});
  window_->verticalHeader()->hide();
  window_->verticalHeader()->setDefaultSectionSize(18);
  window_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  window_->horizontalHeader()->setStretchLastSection(true);
  window_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  window_->setSelectionMode(QAbstractItemView::NoSelection);
  window_->setToolTip(tr("Tracking window of algorithm 5.2, oldest first, after this frame's update"));
  layout->addWidget(window_, 1);
  setFrame(nullptr);
}

QString TrackingView::details() const { return details_->text(); }

void TrackingView::setFrame(const FrameResult* f) {
  if (!f || !f->left_tracking) {
    window_->setRowCount(0);
    details_->setText(f ? tr("no tracking window (the closed-loop tracker is not algorithm 5.2)")
                        : tr("no frame"));
    return;
  }
  const TrackingResult& t = *f->left_tracking;
  QStringList lines;
  QString entry = t.window_entry_id >= 0
                      ? tr("entry #%1 (window position %2)").arg(t.window_entry_id).arg(t.window_position)
                      : tr("no window entry applied");
  lines << tr("<b>%1</b> · %2 · %3 attempt(s) · %4")
               .arg(QString::fromLatin1(name(t.status)), entry)
               .arg(t.attempts)
               .arg(t.searched ? tr("grasp search ran") : tr("no search"));
  const QString tr_text = translationSummary(t.translation.diagnostics);
  if (!tr_text.isEmpty()) {
    QString s = tr("translation %1").arg(tr_text.toHtmlEscaped());
    if (!t.translation.ok && !t.translation.message.empty())
      s += QStringLiteral(" · <span style='color:#b00000'>%1</span>")
               .arg(QString::fromStdString(t.translation.message).toHtmlEscaped());
    lines << s;
  }
  if (!t.message.empty()) lines << QString::fromStdString(t.message).toHtmlEscaped();
  details_->setText(lines.join(QStringLiteral("<br>")));

  window_->setRowCount(static_cast<int>(t.window.size()));
  for (int r = 0; r < static_cast<int>(t.window.size()); ++r) {
    const WindowSummary& w = t.window[static_cast<std::size_t>(r)];
    const bool applied = w.id == t.window_entry_id;
    const QString cells[7] = {QString::number(w.id),
                              QString::number(w.origin_frame),
                              QString::number(w.last_frame),
                              QString::number(w.last_failed),
                              px(w.p1_px),
                              px(w.p2_px),
                              applied ? tr("applied") : QString()};
    for (int c = 0; c < 7; ++c) {
      auto* item = window_->item(r, c);
      if (!item) window_->setItem(r, c, item = new QTableWidgetItem);
      item->setText(cells[c]);
      QFont font = item->font();
      font.setBold(applied);
      item->setFont(font);
      item->setForeground(c == 3 && w.last_failed > 0 ? QColor(190, 0, 0) : QColor(0, 0, 0));
    }
  }
}

}  // namespace gw::widgets
