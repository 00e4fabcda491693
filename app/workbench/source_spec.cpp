#include "source_spec.hpp"

#include <QFileInfo>

#include "common/error.hpp"
#include "common/image_file.hpp"
#include "perception/binarization.hpp"
#include "pipeline/engine.hpp"
#include "sources/open_source.hpp"

namespace gw::app {

namespace {

/// A single still image shown as an endless mono sequence of the same frame
/// (so parameter tuning and playback behave as for any source).
class StillImageSource : public FrameSource {
 public:
  StillImageSource(std::string path, cv::Mat gray) : path_(std::move(path)), gray_(std::move(gray)) {}
  std::string description() const override { return "image " + path_; }
  bool isStereo() const override { return false; }
  int frameCount() const override { return 1; }
  std::optional<StereoFrame> next() override {
    if (index_ >= 1) return std::nullopt;
    return frame(index_++);
  }
  bool seekable() const override { return true; }
  std::optional<StereoFrame> frame(int index) override {
    if (index != 0) return std::nullopt;
    StereoFrame f;
    f.index = 0;
    f.left = gray_;
    f.left_name = path_;
    return f;
  }
  void rewind() override { index_ = 0; }

 private:
  std::string path_;
  cv::Mat gray_;
  int index_ = 0;
};

}  // namespace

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
      const cv::Mat img = readImageFile(path);  // PNG, JPEG, ..., GIF; InputError naming the file
      engine.setSource(std::make_unique<StillImageSource>(path, convertToGray8(img).clone()));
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
