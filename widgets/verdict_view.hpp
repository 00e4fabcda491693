#pragma once
// The teaching verdict, painted: a table of criteria (each green or red with its value
// against its threshold) and a few lines below it (type, stability, gripper fit, the
// global quality and its terms), word-wrapped to the widget's width. The widget only
// draws the plain Verdict it is given (teaching_overlays.hpp builds it from the core's
// PairInspection). Painting it is a few drawText calls: a rich-text document laid it out
// again on every parameter edit (~1/5 of the GUI thread's time in benchmark-param-change).
#include <QColor>
#include <QString>
#include <QWidget>

class QPainter;
#include <vector>

namespace gw::widgets {

struct VerdictRow {
  QString criterion, value, comparison, threshold;  ///< "alpha1", "172.3 °", "≥", "160.0"
  bool ok = true;                                   ///< green (holds) or red (fails)
};

struct VerdictLine {
  QString text;
  QColor color;  ///< invalid: the palette's text colour
  bool bold = false;
  bool small = false;  ///< 85 % of the font size
};

struct Verdict {
  std::vector<VerdictRow> rows;    ///< empty: only the lines
  std::vector<VerdictLine> lines;  ///< below the table
  bool operator==(const Verdict& o) const;
  /// Rows ("✓ alpha1 172.3 ° ≥ 160.0") and lines, one per line of text.
  QString plainText() const;
};

class VerdictView : public QWidget {
  Q_OBJECT
 public:
  explicit VerdictView(QWidget* parent = nullptr);
  /// Repaints only when `v` differs from what is shown.
  void setVerdict(Verdict v);
  const Verdict& verdict() const { return verdict_; }
  QString toPlainText() const { return verdict_.plainText(); }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* e) override;

 private:
  /// Lays out (and with a painter, paints) the verdict at `scale` x the font size;
  /// returns the height used, px.
  int draw(QPainter* p, double scale) const;
  Verdict verdict_;
};

}  // namespace gw::widgets
