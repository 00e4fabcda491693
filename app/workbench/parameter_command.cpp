#include "parameter_command.hpp"

#include <QDateTime>

namespace gw::app {

ParameterEditCommand::ParameterEditCommand(SessionDocument* document, ParamValues before, ParamValues after,
                                           const QString& text, bool mergeable)
    : document_(document),
      before_(std::move(before)),
      after_(std::move(after)),
      mergeable_(mergeable),
      time_ms_(QDateTime::currentMSecsSinceEpoch()) {
  setText(text);
}

void ParameterEditCommand::undo() { document_->applyParameterValues(before_); }
void ParameterEditCommand::redo() { document_->applyParameterValues(after_); }

bool ParameterEditCommand::mergeWith(const QUndoCommand* other) {
  auto* o = dynamic_cast<const ParameterEditCommand*>(other);
  if (!o || !o->mergeable_ || !mergeable_) return false;
  // Same single key only.
  if (after_.size() != 1 || o->after_.size() != 1 || after_.begin()->first != o->after_.begin()->first)
    return false;
  if (o->time_ms_ - time_ms_ > 1000) return false;
  after_ = o->after_;
  time_ms_ = o->time_ms_;
  setText(o->text());
  return true;
}

LandmarkEditCommand::LandmarkEditCommand(SessionDocument* document, std::optional<LandmarkSegment> before,
                                         std::optional<LandmarkSegment> after, const QString& text)
    : document_(document), before_(std::move(before)), after_(std::move(after)) {
  setText(text);
}

void LandmarkEditCommand::undo() { document_->setLandmark(before_); }
void LandmarkEditCommand::redo() { document_->setLandmark(after_); }

}  // namespace gw::app
