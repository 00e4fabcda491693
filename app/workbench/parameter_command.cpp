#include "parameter_command.hpp"

#include <QDateTime>

#include "session.hpp"

namespace gw::app {

ParameterEditCommand::ParameterEditCommand(Session* session, nlohmann::json before, nlohmann::json after,
                                           const QString& text, bool mergeable)
    : session_(session),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeable_(mergeable),
      time_ms_(QDateTime::currentMSecsSinceEpoch()) {
  setText(text);
}

void ParameterEditCommand::undo() { session_->applyParameterValues(before_); }
void ParameterEditCommand::redo() { session_->applyParameterValues(after_); }

bool ParameterEditCommand::mergeWith(const QUndoCommand* other) {
  auto* o = dynamic_cast<const ParameterEditCommand*>(other);
  if (!o || !o->mergeable_ || !mergeable_) return false;
  // Same single key only.
  if (after_.size() != 1 || o->after_.size() != 1 || after_.begin().key() != o->after_.begin().key())
    return false;
  if (o->time_ms_ - time_ms_ > 1000) return false;
  after_ = o->after_;
  time_ms_ = o->time_ms_;
  setText(o->text());
  return true;
}

LandmarkEditCommand::LandmarkEditCommand(Session* session, nlohmann::json before, nlohmann::json after,
                                         const QString& text)
    : session_(session), before_(std::move(before)), after_(std::move(after)) {
  setText(text);
}

void LandmarkEditCommand::undo() { session_->setLandmarkJson(before_); }
void LandmarkEditCommand::redo() { session_->setLandmarkJson(after_); }

}  // namespace gw::app
