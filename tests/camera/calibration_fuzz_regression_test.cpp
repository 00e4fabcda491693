// Inputs found by the libFuzzer target gw_fuzz_calibration (tests/fuzz) that
// once escaped readCalibrationFile as something other than an InputError.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

// A YAML file with a mangled matrix header ("   :d td" instead of "dt: d") and
// 0xff bytes in a key: OpenCV's parser threw std::length_error
// ("basic_string::_M_create"), a message naming neither the file nor the problem.
TEST(CalibrationFuzzRegression, MangledYamlIsAnInputErrorNamingTheFile) {
  const std::string text =
      "%YAML:1.0\n"
      "---\n"
      "format_version: 1\n"
      "image_width: 640\n"
      "image_height: 480\n"
      "left_camera_matrix: !!opencv-matrix\n"
      "   rows: 3\n"
      "   cols: 3\n"
      "   :d td\n"
      "   data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]\n"
      "right_camera" +
      std::string(11, '\xff') +
      "_matrix: !!opencv-matrix\n"
      "   rows: 3\n"
      "   cols: 3\n"
      "   dt: d\n"
      "   data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]\n"
      "T: !!open. ]\n"
      "left_mount: ";
  const std::string path = test::tempDir() + "/fuzz_regression_calibration.yml";
  std::ofstream(path, std::ios::binary) << text;
  try {
    readCalibrationFile(path);
    FAIL() << "a mangled calibration file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("malformed calibration file"), std::string::npos) << e.what();
  }
}

// A YAML file whose matrix "T" lost its "rows" (mangled to "rows:$3"): OpenCV's
// reader allocated 17 GB for it (the process ran out of memory). Matrices are
// now refused above 16 elements or without integer rows and cols.
TEST(CalibrationFuzzRegression, MatrixWithoutUsableRowsIsRefusedBeforeAllocating) {
  const std::string text = R"(%YAML:1.0
---
format_version: 1
image_width: 640
image_height: 480
left_camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]
right_camera_matrix: !!openct-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]
T: !!opencv-matrix
   rows:$3
   cols: 1
   dt: d
   data: [ -0.12, 0., 0. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
letf_mount: )";
  const std::string path = test::tempDir() + "/fuzz_regression_calibration_oom.yml";
  std::ofstream(path, std::ios::binary) << text;
  try {
    readCalibrationFile(path);
    FAIL() << "a calibration file with a mangled matrix was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("T: a calibration matrix needs integer rows and cols"),
              std::string::npos)
        << e.what();
  }
}

// An XML file cut short after an attribute's '=' ("<camera_matrix type_id=\n" at the end):
// OpenCV 4.6's XML reader dereferenced null (SEGV). Unterminated tags and unquoted attribute
// values are refused before OpenCV reads the file.
TEST(CalibrationFuzzRegression, XmlCutAfterAnAttributesEqualsSignIsAnInputError) {
  const std::string text = std::string("\x02") +
                           "<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width>640</image_width>\n"
                           "<image_height>480</image_height>\n<camera_matrix type_id=\n";
  for (const char* ext : {".xml", ".yml"}) {
    SCOPED_TRACE(ext);
    const std::string path = test::tempDir() + "/cut" + ext;
    std::ofstream(path, std::ios::binary) << text;
    try {
      readCalibrationFile(path);
      FAIL() << "a cut XML file was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find("XML attribute without a quoted value"), std::string::npos)
          << e.what();
    }
  }
}

// A YAML file with NUL bytes inside keys and a value: OpenCV 4.6's YAML reader never
// returned on it (the fuzzer's 30 s timeout). NUL bytes are refused before OpenCV reads.
TEST(CalibrationFuzzRegression, NulBytesAreRefusedBeforeOpenCvReadsTheFile) {
  const std::string piece = std::string(
                                "%YAML:1.0\n---he\xe9ght: \xd5"
                                "80\nl") +
                            '\0' + "2t_";
  const std::string text =
      piece + piece + "camera_mat_camercamera_mat_camera_matrix: \"!opencv-m" + '\0' + "{\n  r";
  for (const char* ext : {".yml", ".xml"}) {
    SCOPED_TRACE(ext);
    const std::string path = test::tempDir() + "/nul_bytes" + ext;
    std::ofstream(path, std::ios::binary) << text;
    try {
      readCalibrationFile(path);
      FAIL() << "a file with NUL bytes was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find("NUL byte at offset 26"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace gw
