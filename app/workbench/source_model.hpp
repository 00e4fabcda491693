#pragma once
// What the workbench reads frames from: the source the engine opened last (its spec,
// description, frame count, stereo or mono) and the calibration it brings itself (the
// simulated head of a scene, a rendered sequence's calibration). Set only when the engine's
// thread reports the source open (EngineClient::sourceOpened), so it always describes the
// source the frames come from; opening is asked through the Session.
#include <QObject>
#include <QString>
#include <optional>

#include "camera/camera_model.hpp"
#include "source_spec.hpp"

namespace gw::app {

/// A source as the engine's thread reports it open (typed: no JSON between threads).
struct OpenedSource {
  SourceSpec spec;
  QString description;
  int frame_count = -1;  ///< -1: unknown (live camera, stream)
  bool stereo = false;
  std::optional<StereoCalibration> calibration;  ///< the source's own, if it has one
};

class SourceModel : public QObject {
  Q_OBJECT
 public:
  explicit SourceModel(QObject* parent = nullptr) : QObject(parent) {}

  const SourceSpec& spec() const { return opened_.spec; }
  const QString& description() const { return opened_.description; }
  int frameCount() const { return opened_.frame_count; }
  bool stereo() const { return opened_.stereo; }
  const std::optional<StereoCalibration>& calibration() const { return opened_.calibration; }

  /// The engine opened `s`: replaces the description and emits changed().
  void setOpened(OpenedSource s) {
    opened_ = std::move(s);
    emit changed();
  }

 signals:
  void changed();

 private:
  OpenedSource opened_;
};

}  // namespace gw::app
