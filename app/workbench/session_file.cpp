#include "session_file.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <fstream>
#include <sstream>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "session.hpp"
#include "target/landmark.hpp"

namespace gw::app {

nlohmann::json sessionToJson(const Session& s) {
  nlohmann::json j;
  j["format"] = "grasp-workbench-session";
  j["version"] = kSessionVersion;
  j["source"] = s.source().toJson();
  const FramePtr f = s.playback()->currentFrame();
  j["frame_index"] = f ? f->frame_index : 0;
  j["parameters"] = s.parameters().toJson();
  j["calibration"] = s.calibrationJson();
  j["landmark"] = s.landmarkJson();
  j["robot"] = s.robotChoice().toJson();
  j["panels"] = s.savePanelStates();
  return j;
}

void saveSessionFile(const Session& s, const QString& path) {
  writeFileAtomic(path.toStdString(), sessionToJson(s).dump(2) + "\n");
}

nlohmann::json readSessionFile(const Session& s, const QString& path) {
  const std::string p = path.toStdString();
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p, "cannot open the session file");
  std::stringstream ss;
  ss << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p, std::string("not a valid session file (corrupt JSON: ") + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != "grasp-workbench-session")
    throw InputError(p, "not a Grasp Workbench session file (\"format\" is missing or wrong)");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw InputError(p, "the session file has no version number");
  const int version = j["version"].get<int>();
  if (version > kSessionVersion)
    throw InputError(p, "the session was written by a newer workbench (version " + std::to_string(version) +
                            ", this one reads up to " + std::to_string(kSessionVersion) + ")");
  if (version < 1) throw InputError(p, "unsupported session version " + std::to_string(version));
  try {
    if (j.contains("source")) SourceSpec::fromJson(j["source"]);
    if (j.contains("parameters")) {
      ParameterSet copy = s.parameters();
      copy.fromJson(j["parameters"]);
    }
    if (j.contains("calibration") && !j["calibration"].is_null()) calibrationFromJson(j["calibration"], p);
    if (j.contains("landmark") && !j["landmark"].is_null()) landmarkFromJson(j["landmark"], p);
    if (j.contains("robot")) RobotChoice::fromJson(j["robot"]);
    if (j.contains("frame_index") && !j["frame_index"].is_number_integer())
      throw InputError(p, "\"frame_index\" must be an integer");
  } catch (const InputError& e) {
    throw InputError(p, e.what());
  } catch (const std::exception& e) {
    throw InputError(p, std::string("invalid session: ") + e.what());
  }
  // Relative source paths are relative to the session file.
  if (j.contains("source") && j["source"].contains("path")) {
    const QString src = QString::fromStdString(j["source"].value("path", std::string()));
    if (!src.isEmpty() && QFileInfo(src).isRelative() && j["source"].value("kind", std::string()) != "camera")
      j["source"]["path"] = QFileInfo(path).absoluteDir().filePath(src).toStdString();
  }
  return j;
}

void applySession(Session& s, const nlohmann::json& j) {
  if (j.contains("parameters")) s.applyParameterValues(j["parameters"]);
  s.undoStack()->clear();
  if (j.contains("calibration")) s.setCalibrationJson(j["calibration"]);
  if (j.contains("landmark")) s.setLandmarkJson(j["landmark"]);
  if (j.contains("panels")) s.restorePanelStates(j["panels"]);
  // Before the source: a scene opens with the session's robot (a DDS choice in a build
  // without DDS is logged and the in-process robot kept).
  const RobotChoice robot = j.contains("robot") ? RobotChoice::fromJson(j["robot"]) : RobotChoice{};
  if (!(robot == s.robotChoice()) && s.setRobotChoice(robot)) s.engine()->waitIdle(30000);
  if (j.contains("source")) {
    const SourceSpec spec = SourceSpec::fromJson(j["source"]);
    if (!spec.empty() && !(spec == s.source())) {
      s.openSource(spec);
      s.engine()->waitIdle(30000);
    }
  }
  const int frame = j.value("frame_index", 0);
  const FramePtr cur = s.playback()->currentFrame();
  if (!cur || cur->frame_index != frame) s.playback()->jumpToFrame(frame);
}

void loadSessionFile(Session& s, const QString& path) { applySession(s, readSessionFile(s, path)); }

bool isSessionFile(const QString& path) {
  if (path.endsWith(".gwsession", Qt::CaseInsensitive)) return true;
  if (!path.endsWith(".json", Qt::CaseInsensitive)) return false;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return false;
  return f.read(4096).contains("grasp-workbench-session");
}

}  // namespace gw::app
