#include "widgets/verdict_view.hpp"

#include <QPaintEvent>
#include <QPainter>
#include <algorithm>

namespace gw::widgets {
namespace {

const QColor kOk(32, 160, 64), kFail(224, 48, 48);
constexpr int kPadPx = 4, kGapPx = 8;

bool sameRow(const VerdictRow& a, const VerdictRow& b) {
  return a.ok == b.ok && a.criterion == b.criterion && a.value == b.value && a.comparison == b.comparison &&
         a.threshold == b.threshold;
}

bool sameLine(const VerdictLine& a, const VerdictLine& b) {
  return a.bold == b.bold && a.small == b.small && a.color == b.color && a.text == b.text;
}

}  // namespace

bool Verdict::operator==(const Verdict& o) const {
  return std::equal(rows.begin(), rows.end(), o.rows.begin(), o.rows.end(), sameRow) &&
         std::equal(lines.begin(), lines.end(), o.lines.begin(), o.lines.end(), sameLine);
}

QString Verdict::plainText() const {
  QStringList out;
  for (const VerdictRow& r : rows)
    out << QString("%1 %2 %3 %4 %5").arg(r.ok ? "✓" : "✗", r.criterion, r.value, r.comparison, r.threshold);
  for (const VerdictLine& l : lines) out << l.text;
  return out.join('\n');
}

VerdictView::VerdictView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent, false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void VerdictView::setVerdict(Verdict v) {
  if (v == verdict_) return;
  verdict_ = std::move(v);
  update();
}

QSize VerdictView::sizeHint() const {
  const int line = fontMetrics().lineSpacing();
  return {260, static_cast<int>(verdict_.rows.size() + 1 + 2 * verdict_.lines.size()) * line + 2 * kPadPx};
}

QSize VerdictView::minimumSizeHint() const { return {200, 4 * fontMetrics().lineSpacing()}; }

int VerdictView::draw(QPainter* p, double scale) const {
  QFont base = font();
  base.setPointSizeF(base.pointSizeF() * scale);
  QFont bold = base;
  bold.setBold(true);
  const QFontMetrics fm(base), bm(bold);  // the header row is bold: wider than the rows' font
  const int line = fm.lineSpacing(), w = std::max(1, width() - 2 * kPadPx);
  int y = kPadPx;
  if (!verdict_.rows.empty()) {
    // Columns: criterion | value (right) | comparison | threshold (right).
    int c0 = bm.horizontalAdvance(tr("criterion")), c1 = bm.horizontalAdvance(tr("value")), c2 = 0,
        c3 = bm.horizontalAdvance(tr("threshold"));
    for (const VerdictRow& r : verdict_.rows) {
      c0 = std::max(c0, fm.horizontalAdvance("✗ " + r.criterion));
      c1 = std::max(c1, fm.horizontalAdvance(r.value));
      c2 = std::max(c2, fm.horizontalAdvance(r.comparison));
      c3 = std::max(c3, fm.horizontalAdvance(r.threshold));
    }
    const int x1 = kPadPx + c0 + kGapPx, x2 = x1 + c1 + kGapPx / 2, x3 = x2 + c2 + kGapPx / 2;
    if (p) {
      p->setFont(bold);
      p->setPen(palette().color(QPalette::WindowText));
      p->drawText(QRect(kPadPx, y, c0, line), Qt::AlignLeft | Qt::AlignVCenter, tr("criterion"));
      p->drawText(QRect(x1, y, c1, line), Qt::AlignRight | Qt::AlignVCenter, tr("value"));
      p->drawText(QRect(x3, y, c3, line), Qt::AlignRight | Qt::AlignVCenter, tr("threshold"));
      p->setFont(base);
    }
    y += line;
    for (const VerdictRow& r : verdict_.rows) {
      if (p) {
        p->setPen(r.ok ? kOk : kFail);
        p->drawText(QRect(kPadPx, y, c0, line), Qt::AlignLeft | Qt::AlignVCenter,
                    QString(r.ok ? "✓ " : "✗ ") + r.criterion);
        p->drawText(QRect(x1, y, c1, line), Qt::AlignRight | Qt::AlignVCenter, r.value);
        p->drawText(QRect(x2, y, c2, line), Qt::AlignHCenter | Qt::AlignVCenter, r.comparison);
        p->drawText(QRect(x3, y, c3, line), Qt::AlignRight | Qt::AlignVCenter, r.threshold);
      }
      y += line;
    }
    y += line / 3;
  }
  for (const VerdictLine& l : verdict_.lines) {
    QFont f = l.bold ? bold : base;
    if (l.small) f.setPointSizeF(f.pointSizeF() * 0.85);
    const QRect r = QFontMetrics(f).boundingRect(QRect(kPadPx, y, w, 10000), Qt::TextWordWrap, l.text);
    if (p) {
      p->setFont(f);
      p->setPen(l.color.isValid() ? l.color : palette().color(QPalette::WindowText));
      p->drawText(QRect(kPadPx, y, w, r.height()), Qt::TextWordWrap, l.text);
    }
    y += r.height() + 1;
  }
  return y;
}

void VerdictView::paintEvent(QPaintEvent*) {
  // The largest font scale (down to 70 %) at which everything fits: a narrow or low dock
  // gets a smaller verdict, never a clipped one.
  double scale = 1.0;
  while (scale > 0.75 && draw(nullptr, scale) > height()) scale -= 0.05;
  QPainter p(this);
  draw(&p, scale);
}

}  // namespace gw::widgets
