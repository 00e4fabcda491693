#pragma once
// Undoable edits of the SessionDocument: each holds the values before and after.
// Consecutive edits of the same single parameter merge within one second (holding a
// spin box arrow is one undo step).
#include <QUndoCommand>
#include <optional>

#include "session_document.hpp"

namespace gw::app {

class ParameterEditCommand : public QUndoCommand {
 public:
  ParameterEditCommand(SessionDocument* document, ParamValues before, ParamValues after, const QString& text,
                       bool mergeable);
  void undo() override;
  void redo() override;
  int id() const override { return mergeable_ ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  SessionDocument* document_;
  ParamValues before_, after_;
  bool mergeable_;
  qint64 time_ms_;  ///< creation time: only edits within 1 s merge
};

/// Undoable landmark change (learned in the wizard, loaded with a calibration):
/// the landmark before and after (nullopt = the default landmark).
class LandmarkEditCommand : public QUndoCommand {
 public:
  LandmarkEditCommand(SessionDocument* document, std::optional<LandmarkSegment> before,
                      std::optional<LandmarkSegment> after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  SessionDocument* document_;
  std::optional<LandmarkSegment> before_, after_;
};

}  // namespace gw::app
