#include "source_spec.hpp"

#include <QFileInfo>

#include "common/error.hpp"
#include "pipeline/engine.hpp"
#include "sources/image_sources.hpp"
#include "sources/open_source.hpp"

namespace gw::app {

const char* kindName(SourceSpec::Kind k) {
  switch (k) {
    case SourceSpec::Kind::None:
      return "none";
    case SourceSpec::Kind::Scene:
      return "scene";
    case SourceSpec::Kind::Image:
      return "image";
    case SourceSpec::Kind::Folder:
      return "folder";
    case SourceSpec::Kind::Video:
      return "video";
    case SourceSpec::Kind::Camera:
      return "camera";
    case SourceSpec::Kind::Remote:
      return "remote";
  }
  return "none";
}

QString SourceSpec::describe() const {
  if (kind == Kind::None) return QStringLiteral("no source");
  return QStringLiteral("%1 %2").arg(QLatin1String(kindName(kind)), QFileInfo(path).fileName().isEmpty()
                                                                        ? path
                                                                        : QFileInfo(path).fileName());
}

nlohmann::json SourceSpec::toJson() const { return {{"kind", kindName(kind)}, {"path", path.toStdString()}}; }

SourceSpec SourceSpec::fromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("kind") || !j["kind"].is_string())
    throw InputError("session", "\"source\" must be an object with a \"kind\"");
  const std::string k = j["kind"].get<std::string>();
  SourceSpec s;
  for (Kind c : {Kind::None, Kind::Scene, Kind::Image, Kind::Folder, Kind::Video, Kind::Camera, Kind::Remote})
    if (k == kindName(c)) s.kind = c;
  if (s.kind == Kind::None && k != "none") throw InputError("session", "unknown source kind \"" + k + "\"");
  s.path = QString::fromStdString(j.value("path", std::string()));
  return s;
}

SourceSpec SourceSpec::guess(const QString& path) {
  SourceSpec s;
  s.path = path;
  if (path.startsWith("dds:")) {
    s.kind = Kind::Remote;
    return s;
  }
  if (path.startsWith("camera:")) {
    s.kind = Kind::Camera;
    s.path = path.mid(7);
    return s;
  }
  const QFileInfo fi(path);
  const QString ext = fi.suffix().toLower();
  if (fi.isDir())
    s.kind = Kind::Folder;
  else if (ext == "json")
    s.kind = Kind::Scene;
  else if (QStringList{"avi", "mp4", "mkv", "mov", "mpg", "mpeg", "webm"}.contains(ext))
    s.kind = Kind::Video;
  else
    s.kind = Kind::Image;
  return s;
}

void openSourceSpec(Engine& engine, const SourceSpec& spec) {
  const std::string path = spec.path.toStdString();
  switch (spec.kind) {
    case SourceSpec::Kind::None:
      throw InputError("", "no source given");
    case SourceSpec::Kind::Scene:
      engine.openScene(path);
      return;
    case SourceSpec::Kind::Image: {
      if (!QFileInfo(spec.path).isFile()) throw InputError(path, "no such file");
      // PNG, JPEG, ..., GIF; InputError naming the file. A colour file is perceived in colour.
      engine.setSource(std::make_unique<SingleImageSource>(path));
      return;
    }
    case SourceSpec::Kind::Folder:
    case SourceSpec::Kind::Video:
      engine.setSource(openSource(path));  // stereo/mono sequence folders, video files
      return;
    case SourceSpec::Kind::Camera:
      engine.setSource(openSource("camera:" + path));
      return;
    case SourceSpec::Kind::Remote:
      engine.setSource(openSource(path));  // registered schemes, e.g. dds: (core/middleware)
      return;
  }
}

}  // namespace gw::app
