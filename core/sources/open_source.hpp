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
// Anything else, or a source that cannot be opened: InputError naming it.
#include <memory>
#include <string>

#include "architecture/frame_source.hpp"
#include "common/enum_table.hpp"

namespace gw {

enum class SourceKind { Scene, StereoFolder, MonoFolder, Video, Image, Camera };
inline constexpr auto kSourceKindTable =
    makeEnumTable<SourceKind>("source kind", {{SourceKind::Scene, "scene"},
                                              {SourceKind::StereoFolder, "stereo folder"},
                                              {SourceKind::MonoFolder, "mono folder"},
                                              {SourceKind::Video, "video"},
                                              {SourceKind::Image, "image"},
                                              {SourceKind::Camera, "camera"}});
constexpr const auto& enumTable(SourceKind) { return kSourceKindTable; }
inline const char* toString(SourceKind k) { return enumName(k); }

/// What a spec designates, without opening it (InputError if unrecognizable).
SourceKind classifySource(const std::string& spec);

std::unique_ptr<FrameSource> openSource(const std::string& spec);

}  // namespace gw
