// libFuzzer target: the core part of a session file. The workbench's loader
// (app/workbench/session_file.cpp, readSessionFile) needs a Qt Session and the
// app's SourceSpec, so it is not reachable without Qt; what it validates with
// core code is fuzzed here in the same order: the JSON, "parameters" (on the
// Engine's full set), "calibration" (calibrationFromJson) and "landmark"
// (landmarkFromJson).
#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/file_io.hpp"
#include "fuzz_support.hpp"
#include "pipeline/engine.hpp"
#include "target/landmark.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const gw::ParameterSet defaults = gw::Engine().parameters();
  const std::string path = gw::fuzz::writeInput(data, size, ".gwsession", "gw_fuzz_session");
  gw::fuzz::expectOnlyGwErrors([&] {
    const nlohmann::json j = gw::readJsonFile(path);
    if (!j.is_object()) return;
    try {
      if (j.contains("parameters")) {
        gw::ParameterSet copy = defaults;
        copy.fromJson(j["parameters"]);
      }
      if (j.contains("calibration") && !j["calibration"].is_null())
        gw::calibrationFromJson(j["calibration"], path);
      if (j.contains("landmark") && !j["landmark"].is_null()) gw::landmarkFromJson(j["landmark"], path);
    } catch (const gw::Error&) {
      throw;
    } catch (const std::exception& e) {
      // readSessionFile turns any other exception into this InputError too.
      throw gw::InputError(path, std::string("invalid session: ") + e.what());
    }
  });
  return 0;
}
