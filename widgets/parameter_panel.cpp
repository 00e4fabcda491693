#include "widgets/parameter_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <cmath>
#include <limits>

namespace gw::widgets {

namespace {

QString tooltipOf(const ParamSpec& s) {
  QString tip = QStringLiteral("<b>%1</b><br>%2")
                    .arg(QString::fromStdString(s.name).toHtmlEscaped(),
                         QString::fromStdString(s.description).toHtmlEscaped());
  const std::string range = s.rangeText();
  if (!range.empty())
    tip += QStringLiteral("<br>range: %1").arg(QString::fromStdString(range).toHtmlEscaped());
  tip += QStringLiteral("<br>default: %1")
             .arg(QString::fromStdString(toString(s.default_value)).toHtmlEscaped());
  return tip;
}

void configureDouble(QDoubleSpinBox* box, const ParamSpec& s) {
  const DoubleEditorFormat f = doubleEditorFormat(s);
  box->setDecimals(f.decimals);
  box->setRange(s.min, s.max);
  box->setSingleStep(f.step);
}

/// Decimals (at most 6) that show x exactly, 0 for an integer value.
int decimalsOf(double x) {
  if (!std::isfinite(x)) return 0;
  for (int d = 0; d < 6; ++d) {
    const double scaled = x * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, std::abs(scaled))) return d;
  }
  return 6;
}

}  // namespace

DoubleEditorFormat doubleEditorFormat(const ParamSpec& s) {
  const double span = s.max - s.min;
  double step = 1.0;
  if (span > 0 && std::isfinite(span)) step = std::pow(10.0, std::floor(std::log10(span / 100.0)));
  step = std::clamp(step, 1e-4, 1e6);
  int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))) + 1, 1, 6);
  const double def = std::holds_alternative<double>(s.default_value) ? std::get<double>(s.default_value) : 0;
  for (double v : {def, s.min}) decimals = std::max(decimals, decimalsOf(v));  // 0.05 shows as 0.05
  return {std::min(decimals, 6), step};
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  qRegisterMetaType<gw::ParamValue>("gw::ParamValue");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* top = new QHBoxLayout;
  filter_ = new QLineEdit(this);
  filter_->setPlaceholderText(tr("Filter parameters..."));
  filter_->setClearButtonEnabled(true);
  filter_->setObjectName("parameterFilter");
  connect(filter_, &QLineEdit::textChanged, this, &ParameterPanel::setFilter);
  auto* reset_all = new QPushButton(tr("Reset all"), this);
  reset_all->setObjectName("resetAll");
  reset_all->setToolTip(tr("Restore every parameter to its default"));
  connect(reset_all, &QPushButton::clicked, this, &ParameterPanel::resetAllRequested);
  top->addWidget(filter_, 1);
  top->addWidget(reset_all);
  layout->addLayout(top);

  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  body_ = new QWidget(scroll);
  body_layout_ = new QVBoxLayout(body_);
  body_layout_->setContentsMargins(0, 0, 0, 0);
  body_layout_->addStretch(1);
  scroll->setWidget(body_);
  layout->addWidget(scroll, 1);
  setMinimumWidth(300);
}

QWidget* ParameterPanel::makeEditor(const ParamSpec& s) {
  const QString name = QString::fromStdString(s.name);
  QWidget* w = nullptr;
  switch (s.type) {
    case ParamType::Double: {
      auto* box = new QDoubleSpinBox;
      configureDouble(box, s);
      if (!s.unit.empty()) box->setSuffix(QStringLiteral(" ") + QString::fromStdString(s.unit));
      box->setKeyboardTracking(false);
      connect(box, &QDoubleSpinBox::valueChanged, this,
              [this, name](double v) { emit valueEdited(name, ParamValue(v)); });
      w = box;
      break;
    }
    case ParamType::Int: {
      auto* box = new QSpinBox;
      const double lo = std::max(s.min, static_cast<double>(std::numeric_limits<int>::min()));
      const double hi = std::min(s.max, static_cast<double>(std::numeric_limits<int>::max()));
      box->setRange(static_cast<int>(lo), static_cast<int>(hi));
      if (!s.unit.empty()) box->setSuffix(QStringLiteral(" ") + QString::fromStdString(s.unit));
      box->setKeyboardTracking(false);
      connect(box, &QSpinBox::valueChanged, this,
              [this, name](int v) { emit valueEdited(name, ParamValue(static_cast<std::int64_t>(v))); });
      w = box;
      break;
    }
    case ParamType::Choice: {
      auto* box = new QComboBox;
      for (const auto& c : s.choices) box->addItem(QString::fromStdString(c));
      connect(box, &QComboBox::activated, this, [this, name, box](int) {
        emit valueEdited(name, ParamValue(box->currentText().toStdString()));
      });
      w = box;
      break;
    }
    case ParamType::Bool: {
      auto* box = new QCheckBox;
      connect(box, &QCheckBox::toggled, this,
              [this, name](bool v) { emit valueEdited(name, ParamValue(v)); });
      w = box;
      break;
    }
    case ParamType::String: {
      auto* edit = new QLineEdit;
      connect(edit, &QLineEdit::editingFinished, this,
              [this, name, edit]() { emit valueEdited(name, ParamValue(edit->text().toStdString())); });
      w = edit;
      break;
    }
  }
  w->setObjectName(name);
  w->setToolTip(tooltipOf(s));
  return w;
}

void ParameterPanel::setParameters(const ParameterSet& params) {
  for (auto& [_, g] : groups_) delete g;
  groups_.clear();
  rows_.clear();
  std::map<std::string, QGridLayout*> grids;
  for (const ParamSpec& s : params.specs()) {
    const std::string group = s.group.empty() ? std::string("general") : s.group;
    if (!groups_.count(group)) {
      auto* box = new QGroupBox(QString::fromStdString(group), body_);
      box->setObjectName(QString::fromStdString("group_" + group));
      auto* grid = new QGridLayout(box);
      grid->setContentsMargins(4, 4, 4, 4);
      grid->setColumnStretch(1, 1);
      body_layout_->insertWidget(body_layout_->count() - 1, box);
      groups_[group] = box;
      grids[group] = grid;
    }
    QGridLayout* grid = grids[group];
    const int r = grid->rowCount();
    Row row;
    row.spec = s;
    row.label = new QLabel(QString::fromStdString(s.name));
    row.label->setToolTip(tooltipOf(s));
    row.editor = makeEditor(s);
    auto* reset = new QToolButton;
    reset->setText(QStringLiteral("\u21BA"));
    reset->setAutoRaise(true);
    reset->setToolTip(
        tr("Reset %1 to its default (%2)")
            .arg(QString::fromStdString(s.name), QString::fromStdString(toString(s.default_value))));
    const QString qname = QString::fromStdString(s.name);
    connect(reset, &QToolButton::clicked, this, [this, qname]() { emit resetRequested(qname); });
    row.reset = reset;
    row.container = groups_[group];
    grid->addWidget(row.label, r, 0);
    grid->addWidget(row.editor, r, 1);
    grid->addWidget(reset, r, 2);
    rows_[s.name] = row;
  }
  setValues(params);
  setFilter(filter_->text());
}

void ParameterPanel::showValue(Row& row, const ParamValue& v, bool is_default) {
  QSignalBlocker block(row.editor);
  // Only what changed is touched: every setFont / setValue re-lays the panel out, and one
  // edit used to pay that for all the rows (benchmark-param-change).
  if (auto* d = qobject_cast<QDoubleSpinBox*>(row.editor)) {
    const double* x = std::get_if<double>(&v);
    const std::int64_t* i = std::get_if<std::int64_t>(&v);
    const double value = x ? *x : i ? static_cast<double>(*i) : d->value();
    if (d->value() != value) d->setValue(value);
  } else if (auto* sp = qobject_cast<QSpinBox*>(row.editor)) {
    if (auto* i = std::get_if<std::int64_t>(&v); i && sp->value() != *i) sp->setValue(static_cast<int>(*i));
  } else if (auto* c = qobject_cast<QComboBox*>(row.editor)) {
    if (auto* s = std::get_if<std::string>(&v)) c->setCurrentText(QString::fromStdString(*s));
  } else if (auto* b = qobject_cast<QCheckBox*>(row.editor)) {
    if (auto* x = std::get_if<bool>(&v)) b->setChecked(*x);
  } else if (auto* e = qobject_cast<QLineEdit*>(row.editor)) {
    if (auto* s = std::get_if<std::string>(&v)) e->setText(QString::fromStdString(*s));
  }
  if (row.label->font().bold() != !is_default) {
    QFont f = row.label->font();
    f.setBold(!is_default);  // changed parameters stand out
    row.label->setFont(f);
  }
  if (row.reset->isEnabled() != !is_default) row.reset->setEnabled(!is_default);
}

void ParameterPanel::setValues(const ParameterSet& params) {
  for (auto& [name, row] : rows_) {
    if (!params.has(name)) continue;
    showValue(row, params.value(name), params.isDefault(name));
  }
}

QWidget* ParameterPanel::editor(const std::string& name) const {
  auto it = rows_.find(name);
  return it == rows_.end() ? nullptr : it->second.editor;
}

void ParameterPanel::setFilter(const QString& text) {
  if (filter_->text() != text) filter_->setText(text);
  std::map<QWidget*, bool> any_visible;
  for (auto& [name, row] : rows_) {
    const bool show = text.isEmpty() || QString::fromStdString(name).contains(text, Qt::CaseInsensitive) ||
                      QString::fromStdString(row.spec.description).contains(text, Qt::CaseInsensitive);
    row.label->setVisible(show);
    row.editor->setVisible(show);
    row.reset->setVisible(show);
    any_visible[row.container] = any_visible[row.container] || show;
  }
  for (auto& [w, vis] : any_visible) w->setVisible(vis);
}

}  // namespace gw::widgets
