#pragma once
// A parameter panel generated from the components' parameter interfaces
// (core/common/parameters.hpp), in the spirit of rqt_reconfigure: one section
// per group (stage), one editor per ParamSpec chosen from its type:
//   Double -> QDoubleSpinBox with the spec's range and unit suffix,
//   Int    -> QSpinBox, Choice -> QComboBox, Bool -> QCheckBox, String -> QLineEdit.
// The description and the range are the tooltip; a per-parameter reset button
// and "Reset all" restore the defaults. The panel never changes a ParameterSet
// itself: it emits valueEdited() and the owner (the Session, through an undo
// command) decides; setValues() then shows the accepted values.
#include <QWidget>
#include <map>
#include <string>

#include "common/parameters.hpp"

class QLineEdit;
class QVBoxLayout;
class QLabel;

namespace gw::widgets {

/// Spin-box format of a double parameter: step about 1/100 of the range (a
/// power of ten, 1e-4 .. 1e6); decimals enough for that step and to show the
/// default and the minimum exactly (at most 6).
struct DoubleEditorFormat {
  int decimals = 1;
  double step = 1;
};
DoubleEditorFormat doubleEditorFormat(const ParamSpec& spec);

class ParameterPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  /// Rebuilds every editor from `params` (specs + current values).
  void setParameters(const ParameterSet& params);
  /// Shows new values without rebuilding and without emitting valueEdited().
  void setValues(const ParameterSet& params);

  /// The editor widget of a parameter (for tests), or nullptr.
  QWidget* editor(const std::string& name) const;
  int editorCount() const { return static_cast<int>(rows_.size()); }
  /// Shows only the parameters whose name/description contains `text`.
  void setFilter(const QString& text);

 signals:
  void valueEdited(const QString& name, const gw::ParamValue& value);
  void resetRequested(const QString& name);
  void resetAllRequested();

 private:
  struct Row {
    ParamSpec spec;
    QWidget* editor = nullptr;
    QLabel* label = nullptr;
    QWidget* reset = nullptr;
    QWidget* container = nullptr;
  };
  QWidget* makeEditor(const ParamSpec& spec);
  void showValue(Row& row, const ParamValue& v, bool is_default);

  QLineEdit* filter_ = nullptr;
  QWidget* body_ = nullptr;
  QVBoxLayout* body_layout_ = nullptr;
  std::map<std::string, Row> rows_;
  std::map<std::string, QWidget*> groups_;
};

}  // namespace gw::widgets

Q_DECLARE_METATYPE(gw::ParamValue)
