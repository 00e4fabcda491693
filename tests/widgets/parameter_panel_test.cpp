#include <gtest/gtest.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>

#include <cmath>

#include "pipeline/behavior.hpp"
#include "widgets/parameter_panel.hpp"

using namespace gw;

namespace {
ParameterSet sampleSet() {
  return ParameterSet({ParamSpec::real("alpha_deg", 160, 90, 180, "deg", "curvature threshold", "grasp"),
                       ParamSpec::integer("sampling_m", 3, 1, 100, "", "m-sampling step", "perception"),
                       ParamSpec::choice("threshold_method", "valley", {"valley", "otsu", "manual"},
                                         "binarization", "perception"),
                       ParamSpec::boolean("use_holes", true, "regions on holes", "grasp")});
}
}  // namespace

TEST(ParameterPanel, EditorsAreGeneratedFromSpecsWithRangesUnitsAndTooltips) {
  widgets::ParameterPanel panel;
  panel.setParameters(sampleSet());
  EXPECT_EQ(panel.editorCount(), 4);
  auto* alpha = qobject_cast<QDoubleSpinBox*>(panel.editor("alpha_deg"));
  ASSERT_NE(alpha, nullptr);
  EXPECT_DOUBLE_EQ(alpha->minimum(), 90);
  EXPECT_DOUBLE_EQ(alpha->maximum(), 180);
  EXPECT_DOUBLE_EQ(alpha->value(), 160);
  EXPECT_EQ(alpha->suffix(), " deg");
  EXPECT_TRUE(alpha->toolTip().contains("curvature threshold"));
  EXPECT_TRUE(alpha->toolTip().contains("[90, 180] deg"));
  auto* m = qobject_cast<QSpinBox*>(panel.editor("sampling_m"));
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->minimum(), 1);
  EXPECT_EQ(m->maximum(), 100);
  auto* method = qobject_cast<QComboBox*>(panel.editor("threshold_method"));
  ASSERT_NE(method, nullptr);
  EXPECT_EQ(method->count(), 3);
  EXPECT_EQ(method->currentText(), "valley");
  EXPECT_NE(qobject_cast<QCheckBox*>(panel.editor("use_holes")), nullptr);
  EXPECT_EQ(panel.editor("nonexistent"), nullptr);
}

TEST(ParameterPanel, EditingEmitsValueEditedAndSetValuesDoesNot) {
  widgets::ParameterPanel panel;
  ParameterSet p = sampleSet();
  panel.setParameters(p);
  QSignalSpy spy(&panel, &widgets::ParameterPanel::valueEdited);
  auto* alpha = qobject_cast<QDoubleSpinBox*>(panel.editor("alpha_deg"));
  alpha->setValue(150);
  ASSERT_EQ(spy.count(), 1);
  EXPECT_EQ(spy.at(0).at(0).toString(), "alpha_deg");
  EXPECT_DOUBLE_EQ(std::get<double>(spy.at(0).at(1).value<ParamValue>()), 150);
  p.set("alpha_deg", 170.0);
  panel.setValues(p);
  EXPECT_EQ(spy.count(), 1);
  EXPECT_DOUBLE_EQ(alpha->value(), 170);
}

TEST(ParameterPanel, ResetButtonsAndFilter) {
  widgets::ParameterPanel panel;
  panel.setParameters(sampleSet());
  QSignalSpy all(&panel, &widgets::ParameterPanel::resetAllRequested);
  panel.findChild<QPushButton*>("resetAll")->click();
  EXPECT_EQ(all.count(), 1);
  panel.setFilter("alpha");
  EXPECT_FALSE(panel.editor("alpha_deg")->isHidden());
  EXPECT_TRUE(panel.editor("sampling_m")->isHidden());
  panel.setFilter("");
  EXPECT_FALSE(panel.editor("sampling_m")->isHidden());
}

// Every double parameter of the behavior (all groups) shows its default, its
// minimum and its step exactly in its spin box (ga_error_threshold 0.05 once showed as 0.1).
TEST(ParameterPanel, EveryDoubleSpinBoxShowsItsDefaultAndStepExactly) {
  widgets::ParameterPanel panel;
  const ParameterSet all(behaviorParameterSpecs());
  panel.setParameters(all);
  int doubles = 0;
  for (const ParamSpec& s : all.specs()) {
    if (!std::holds_alternative<double>(s.default_value)) continue;
    SCOPED_TRACE(s.name);
    auto* box = qobject_cast<QDoubleSpinBox*>(panel.editor(s.name));
    ASSERT_NE(box, nullptr);
    ++doubles;
    const double def = std::get<double>(s.default_value);
    EXPECT_DOUBLE_EQ(box->value(), def);
    EXPECT_EQ(box->valueFromText(box->textFromValue(def)), box->value());
    const double scaled = box->singleStep() * std::pow(10.0, box->decimals());
    EXPECT_NEAR(scaled, std::round(scaled), 1e-6) << "step " << box->singleStep();
    if (s.min > -1e300 && std::abs(s.min) >= 1e-6) EXPECT_DOUBLE_EQ(box->minimum(), s.min);
  }
  EXPECT_GT(doubles, 20);
  const ParamSpec ga = ParamSpec::real("ga_error_threshold", 0.05, 0, 1e9, "", "", "contour");
  EXPECT_EQ(widgets::doubleEditorFormat(ga).decimals, 2);
}
