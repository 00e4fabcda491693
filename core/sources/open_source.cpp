#include "sources/open_source.hpp"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/file_io.hpp"
#include "simulation/simulated_world.hpp"
#include "sources/image_sources.hpp"

namespace fs = std::filesystem;

namespace gw {

namespace {

std::vector<int> cameraDevices(const std::string& spec) {
  std::vector<int> out;
  std::stringstream ss(spec.substr(7));
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const int d = std::stoi(item, &used);
      if (used != item.size() || d < 0) throw std::invalid_argument(item);
      out.push_back(d);
    } catch (const std::exception&) {
      throw InputError(spec, "camera devices must be non-negative integers: \"camera:0\" or \"camera:0,1\"");
    }
  }
  if (out.empty() || out.size() > 2)
    throw InputError(spec, "give one or two camera devices: \"camera:0\" or \"camera:0,1\"");
  return out;
}

bool isJson(const std::string& p) {
  std::string e = fs::path(p).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".json";
}

std::map<std::string, SourceFactory>& schemes() {
  static std::map<std::string, SourceFactory> m;
  return m;
}

const SourceFactory* schemeOf(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return nullptr;
  const auto it = schemes().find(spec.substr(0, colon));
  return it == schemes().end() ? nullptr : &it->second;
}

}  // namespace

void registerSourceScheme(const std::string& scheme, SourceFactory make) {
  schemes()[scheme] = std::move(make);
}

SourceKind classifySource(const std::string& spec) {
  if (schemeOf(spec)) return SourceKind::Remote;
  if (spec.rfind("dds:", 0) == 0)
    throw InputError(spec, "DDS sources need the DDS middleware (Cyclone DDS), which is not built in");
  if (spec.rfind("camera:", 0) == 0) return SourceKind::Camera;
  if (spec == "builtin") return SourceKind::Scene;
  if (spec.empty()) throw InputError("(empty)", "no source given");
  if (fs::is_directory(spec)) {
    if (fs::is_directory(fs::path(spec) / "left")) return SourceKind::StereoFolder;
    return SourceKind::MonoFolder;
  }
  if (!fs::exists(spec))
    throw InputError(spec,
                     "does not exist (expected a scene .json, a folder, a video, an image or camera:N)");
  if (isJson(spec)) return SourceKind::Scene;
  if (isVideoFile(spec)) return SourceKind::Video;
  if (isImageFile(spec)) return SourceKind::Image;
  throw InputError(spec,
                   "unknown source type (expected a scene .json, a folder, a video, an image or camera:N)");
}

std::unique_ptr<FrameSource> openSource(const std::string& spec) {
  switch (classifySource(spec)) {
    case SourceKind::Remote:
      return (*schemeOf(spec))(spec);
    case SourceKind::Camera:
      return std::make_unique<CameraSource>(cameraDevices(spec));
    case SourceKind::Scene: {
      if (spec == "builtin") return std::make_unique<SimulatedWorld>(builtinScene());
      const nlohmann::json j = readJsonFile(spec);
      if (j.is_object() && j.contains("format") && j["format"] != "gw-scene")
        throw InputError(
            spec, "format: this JSON file is a " + j["format"].dump() + ", not a scene (\"gw-scene\")");
      return std::make_unique<SimulatedWorld>(sceneFromJson(j, spec));
    }
    case SourceKind::StereoFolder:
      return std::make_unique<StereoSequenceSource>(spec);
    case SourceKind::MonoFolder:
      return std::make_unique<MonoSequenceSource>(spec);
    case SourceKind::Video:
      return std::make_unique<VideoFileSource>(spec);
    case SourceKind::Image:
      return std::make_unique<SingleImageSource>(spec);
  }
  throw InputError(spec, "unknown source");
}

}  // namespace gw
