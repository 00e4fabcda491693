#pragma once
// One entry point for the CLI and the GUI to open any image source from a
// string (thesis fig. 3.5: the stereo-head sensor, simulated or real).
//
//   "camera:0"  / "camera:0,1"   live camera(s) by device index (mono / stereo)
//   "builtin"                    the built-in simulated scene (simulation/scene.hpp)
//   SCENE.json                   a simulated scene (format "gw-scene")
//   FOLDER with left/ (+ right/) a stereo image sequence
//   FOLDER of images             a mono image sequence
//   VIDEO (.avi .mp4 .mkv ...)   a video file
//   IMAGE (.png .jpg ...)        a single image
//   SCHEME:...                   a source registered with registerSourceScheme() (e.g.
//                                "dds:/left/image_raw,/right/image_raw", core/middleware)
// Anything else, or a source that cannot be opened: InputError naming it.
#include <functional>
#include <memory>
#include <string>

#include "architecture/frame_source.hpp"
#include "common/enum_table.hpp"

namespace gw {

enum class SourceKind { Scene, StereoFolder, MonoFolder, Video, Image, Camera, Remote };
inline constexpr auto kSourceKindTable =
    makeEnumTable<SourceKind>("source kind", {{SourceKind::Scene, "scene"},
                                              {SourceKind::StereoFolder, "stereo folder"},
                                              {SourceKind::MonoFolder, "mono folder"},
                                              {SourceKind::Video, "video"},
                                              {SourceKind::Image, "image"},
                                              {SourceKind::Camera, "camera"},
                                              {SourceKind::Remote, "remote"}});
constexpr const auto& enumTable(SourceKind) { return kSourceKindTable; }
inline const char* toString(SourceKind k) { return enumName(k); }

/// What a spec designates, without opening it (InputError if unrecognizable).
SourceKind classifySource(const std::string& spec);

std::unique_ptr<FrameSource> openSource(const std::string& spec);

/// Makes openSource() open "SCHEME:..." specs with `make` (given the whole spec); kind Remote.
/// "dds:" without a registration: InputError saying the DDS middleware is not built in.
using SourceFactory = std::function<std::unique_ptr<FrameSource>(const std::string& spec)>;
void registerSourceScheme(const std::string& scheme, SourceFactory make);

}  // namespace gw
