#pragma once
// What the session opened: a simulated scene, an image, a sequence folder, a
// video file or a camera. Saved in session files; opened by openSourceSpec()
// in the engine's worker thread.
#include <QString>
#include <memory>
#include <nlohmann/json.hpp>

namespace gw {
class Engine;
}

namespace gw::app {

struct SourceSpec {
  enum class Kind { None, Scene, Image, Folder, Video, Camera, Remote };
  Kind kind = Kind::None;
  QString path;  ///< file / folder path, or the camera index as text

  bool empty() const { return kind == Kind::None; }
  QString describe() const;  ///< "scene default.json", "image pic1.png", ...
  nlohmann::json toJson() const;
  static SourceSpec fromJson(
      const nlohmann::json& j);  ///< ParameterError-free: throws InputError("session", ...)
  /// Guesses the kind of a path from the file system: folder, scene (.json), video
  /// (.avi .mp4 .mkv .mov .mpg), image (everything else), camera ("camera:N"), remote
  /// ("dds:/left/image_raw,/right/image_raw": two ROS 2 image topics, core/middleware).
  static SourceSpec guess(const QString& path);
  bool operator==(const SourceSpec&) const = default;
};

const char* kindName(SourceSpec::Kind k);

/// Opens `spec` on `engine` (scene -> openScene, else setSource with the matching
/// FrameSource). Throws gw::InputError with a readable message on failure.
void openSourceSpec(Engine& engine, const SourceSpec& spec);

}  // namespace gw::app
