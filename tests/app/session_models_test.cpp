// The Session's three models: the document (typed parameters, calibration and landmark
// with their undo stack), the source model and the selection (view state). The selection
// belongs to the frame it was made on, whatever order the frameChanged() receivers run in;
// the document's edits are undoable, refused whole when one value is bad, and reach the
// engine as typed values.
#include <gtest/gtest.h>
#include <QSignalSpy>

#include "camera/calibration_io.hpp"
#include "session_document.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::sceneDefault;
using gw::test::Workbench;

TEST(SelectionModel, ASelectionIsVoidOnceAnotherFrameIsShownForEveryReceiver) {
  Workbench b;
  b.open(sceneDefault());
  b.steps(1);
  std::vector<int> seen;  // what a receiver connected after the Session reads
  QObject::connect(b.session.playback(), &PlaybackController::frameChanged,
                   [&] { seen.push_back(b.session.selectedGraspIndex()); });
  b.session.setSelectedGraspIndex(1);
  EXPECT_EQ(b.session.selectedGraspIndex(), 1);
  EXPECT_EQ(b.session.selection()->selectedGraspIndex(), 1);
  b.steps(1);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), -1);
  EXPECT_EQ(b.session.selectedGraspIndex(), -1);
  b.session.setSelectedGraspIndex(2);  // a selection on the new frame holds while it is shown
  EXPECT_EQ(b.session.selectedGraspIndex(), 2);
  b.session.playback()->stepBack();
  EXPECT_EQ(b.session.selectedGraspIndex(), -1);
}

TEST(SelectionModel, TheHighlightIsForwardedAndSignalledOncePerChange) {
  Workbench b;
  QSignalSpy spy(&b.session, &Session::highlightChanged);
  b.session.setHighlightedPoint(0, 12);
  b.session.setHighlightedPoint(0, 12);
  EXPECT_EQ(spy.count(), 1);
  EXPECT_EQ(b.session.highlightContour(), 0);
  EXPECT_EQ(b.session.highlightIndex(), 12);
  EXPECT_EQ(b.session.selection()->highlightIndex(), 12);
}

TEST(SessionDocument, EditsAreUndoableAndABadValueRefusesTheWholeEdit) {
  Workbench b;
  SessionDocument* doc = b.session.document();
  QSignalSpy changed(doc, &SessionDocument::parametersChanged);
  const double alpha = doc->parameters().getDouble("alpha_deg");
  ASSERT_TRUE(doc->editParameters({{"alpha_deg", alpha - 5}, {"beta_deg", 12.0}}, "two values"));
  EXPECT_DOUBLE_EQ(b.session.parameters().getDouble("alpha_deg"), alpha - 5);
  EXPECT_DOUBLE_EQ(b.session.parameters().getDouble("beta_deg"), 12.0);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.last().at(0).value<ParamValues>().size(), 2u);

  EXPECT_FALSE(doc->editParameters({{"alpha_deg", 100.0}, {"beta_deg", 1e9}}, "one bad value"));
  EXPECT_DOUBLE_EQ(doc->parameters().getDouble("alpha_deg"), alpha - 5);  // nothing changed
  EXPECT_FALSE(b.errors.isEmpty());                                // reported through the Session's log
  EXPECT_TRUE(changed.last().at(0).value<ParamValues>().empty());  // the views show the kept values

  b.session.undoStack()->undo();
  EXPECT_DOUBLE_EQ(doc->parameters().getDouble("alpha_deg"), alpha);
  EXPECT_THROW(doc->valuesFromJson({{"no_such_parameter", 1}}), ParameterError);
}

TEST(SessionDocument, TheLandmarkIsTypedAndItsUndoRestoresTheDefault) {
  Workbench b;
  SessionDocument* doc = b.session.document();
  LandmarkSegment lm;
  lm.depth_m = {0.4, 0.41};
  lm.p_px[0][0] = {100, 400};
  lm.p_px[0][1] = {300, 400};
  lm.p_px[1][0] = {90, 400};
  lm.p_px[1][1] = {290, 400};
  doc->editLandmark(lm, "test landmark");
  ASSERT_TRUE(doc->landmark().has_value());
  EXPECT_EQ(*doc->landmark(), lm);
  EXPECT_EQ(b.session.landmarkJson(), landmarkToJson(lm));  // the file form, for session files
  const int undo_count = b.session.undoStack()->count();
  doc->editLandmark(lm, "the same landmark");  // no edit
  EXPECT_EQ(b.session.undoStack()->count(), undo_count);
  b.session.undoStack()->undo();
  EXPECT_FALSE(doc->landmark().has_value());
  EXPECT_TRUE(b.session.landmarkJson().is_null());
}

TEST(SourceModel, DescribesTheSourceTheEngineOpenedWithItsOwnCalibration) {
  Workbench b;
  QSignalSpy changed(&b.session, &Session::sourceChanged);
  b.open(sceneDefault());
  EXPECT_EQ(changed.count(), 1);
  const SourceModel* src = b.session.sourceModel();
  EXPECT_EQ(src->spec().kind, SourceSpec::Kind::Scene);
  EXPECT_TRUE(src->stereo());
  ASSERT_TRUE(src->calibration().has_value());  // the scene's simulated head
  EXPECT_FALSE(b.session.document()->calibration().has_value());
  ASSERT_TRUE(b.session.effectiveCalibration().has_value());
  EXPECT_EQ(b.session.effectiveCalibrationJson(), calibrationToJson(*src->calibration()));
}
