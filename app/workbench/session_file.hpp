#pragma once
// The session file (versioned JSON): source, frame index, all parameters,
// calibration and landmark, per-panel states and the dock layout.
//   {"format": "grasp-workbench-session", "version": 1, "source": {...},
//    "frame_index": 12, "parameters": {...}, "calibration": {...} | null,
//    "landmark": {...} | null, "robot": {...} (robot_choice.hpp), "panels": {...}, "layout": {...}}
// Saving is atomic (gw::writeFileAtomic). Loading validates everything first
// (format, version, parameters, source) and only then applies, so a corrupt
// or newer file is refused with an InputError and the current state is kept.
#include <QString>
#include <nlohmann/json.hpp>

namespace gw::app {

class Session;

inline constexpr int kSessionVersion = 1;

/// The session as JSON (panel states and layout come from the registered panels).
nlohmann::json sessionToJson(const Session& s);
void saveSessionFile(const Session& s, const QString& path);
/// Parses and validates a session file without applying it. Throws gw::InputError.
nlohmann::json readSessionFile(const Session& s, const QString& path);
/// Applies a validated session (source, parameters, calibration, panels, then frame index).
void applySession(Session& s, const nlohmann::json& j);
/// readSessionFile + applySession.
void loadSessionFile(Session& s, const QString& path);
/// A .gwsession file, or a .json file whose first 4 KiB name the session format
/// (a scene or parameter JSON is not a session).
bool isSessionFile(const QString& path);

}  // namespace gw::app
