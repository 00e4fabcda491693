// libFuzzer target: calibration files (readCalibrationFile) in the three formats
// it reads; the first byte picks JSON, YAML or XML, the rest is the file.
#include "camera/calibration_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* exts[] = {".json", ".yml", ".xml"};
  const std::string path = gw::fuzz::writeInput(data + 1, size - 1, exts[data[0] % 3], "gw_fuzz_calib");
  gw::fuzz::expectOnlyGwErrors([&] { gw::readCalibrationFile(path); });
  return 0;
}
