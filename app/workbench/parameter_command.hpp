#pragma once
// Undoable parameter edits: each holds the values before and after (JSON
// objects name -> value). Consecutive edits of the same single parameter merge
// within one second (holding a spin box arrow is one undo step).
#include <QUndoCommand>
#include <nlohmann/json.hpp>

namespace gw::app {

class Session;

class ParameterEditCommand : public QUndoCommand {
 public:
  ParameterEditCommand(Session* session, nlohmann::json before, nlohmann::json after, const QString& text,
                       bool mergeable);
  void undo() override;
  void redo() override;
  int id() const override { return mergeable_ ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  Session* session_;
  nlohmann::json before_, after_;
  bool mergeable_;
  qint64 time_ms_;  ///< creation time: only edits within 1 s merge
};

/// Undoable landmark change (learned in the wizard, loaded with a calibration):
/// the landmark JSON before and after (null = the default landmark).
class LandmarkEditCommand : public QUndoCommand {
 public:
  LandmarkEditCommand(Session* session, nlohmann::json before, nlohmann::json after, const QString& text);
  void undo() override;
  void redo() override;

 private:
  Session* session_;
  nlohmann::json before_, after_;
};

}  // namespace gw::app
