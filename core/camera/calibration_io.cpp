#include "camera/calibration_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include <opencv2/core/persistence.hpp>

#include "camera/json_fields.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"

namespace gw {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool isFileStorageExt(const std::string& ext) { return ext == ".yml" || ext == ".yaml" || ext == ".xml"; }

// Runs validate() and turns its ParameterError into an InputError naming the file.
void validateFor(const StereoCalibration& c, const std::string& path, const std::string& field) {
  try {
    c.validate(field.empty() ? "calibration" : field);
  } catch (const ParameterError& e) {
    throw InputError(path, e.what());
  }
}

nlohmann::json intrinsicsToJson(const CameraIntrinsics& c) {
  return {{"u0_px", c.u0_px},
          {"v0_px", c.v0_px},
          {"f_m", c.f_m},
          {"ku", c.ku},
          {"kv", c.kv},
          {"du_m", c.du_m},
          {"dv_m", c.dv_m},
          {"width_px", c.width_px},
          {"height_px", c.height_px}};
}

nlohmann::json mountToJson(const CameraMount& m) {
  return {{"tx_m", m.tx_m}, {"ty_m", m.ty_m}, {"tz_m", m.tz_m}, {"alpha_rad", m.alpha_rad}};
}

CameraIntrinsics intrinsicsFromCamera(const JsonFields& cam) {
  if (cam.has("intrinsics") && cam.has("camera_matrix"))
    cam.fail("camera_matrix", "give either \"intrinsics\" or \"camera_matrix\", not both");
  if (cam.has("intrinsics")) {
    const JsonFields in = cam.object("intrinsics");
    in.rejectUnknown({"u0_px", "v0_px", "f_m", "ku", "kv", "du_m", "dv_m", "width_px", "height_px"});
    CameraIntrinsics c;
    c.u0_px = in.number("u0_px");
    c.v0_px = in.number("v0_px");
    c.f_m = in.numberIn("f_m", 1e-9, 10.0);
    c.ku = in.numberIn("ku", 1.0, 1e-9, 1e9);
    c.kv = in.numberIn("kv", 1.0, 1e-9, 1e9);
    c.du_m = in.numberIn("du_m", 1e-12, 1.0);
    c.dv_m = in.numberIn("dv_m", 1e-12, 1.0);
    c.width_px = in.integer("width_px", 1, 100000);
    c.height_px = in.integer("height_px", 1, 100000);
    return c;
  }
  if (!cam.has("camera_matrix")) cam.fail("intrinsics", "missing (give \"intrinsics\" or \"camera_matrix\")");
  const auto& km = cam.raw("camera_matrix");
  if (!km.is_array() || km.size() != 3)
    cam.fail("camera_matrix", "must be a 3x3 array [[fx,0,u0],[0,fy,v0],[0,0,1]]");
  cv::Matx33d K;
  for (int r = 0; r < 3; ++r) {
    if (!km[r].is_array() || km[r].size() != 3) cam.fail("camera_matrix", "must be a 3x3 array");
    for (int c = 0; c < 3; ++c) {
      if (!km[r][c].is_number()) cam.fail("camera_matrix", "elements must be numbers");
      K(r, c) = km[r][c].get<double>();
    }
  }
  const int w = cam.integer("width_px", 1, 100000), h = cam.integer("height_px", 1, 100000);
  const double pix = cam.numberIn("pixel_size_m", 7.5e-6, 1e-12, 1.0);
  try {
    return CameraIntrinsics::fromCameraMatrix(K, {w, h}, pix);
  } catch (const ParameterError& e) {
    cam.fail("camera_matrix", e.what());
  }
}

CameraMount mountFromJson(const JsonFields& m) {
  m.rejectUnknown({"tx_m", "ty_m", "tz_m", "alpha_rad"});
  return CameraMount{m.number("tx_m"), m.number("ty_m"), m.number("tz_m"), m.number("alpha_rad", 0.0)};
}

// ---------------------------------------------------------------- FileStorage

cv::Mat readMat(const cv::FileStorage& fs, std::initializer_list<const char*> names, std::string* found) {
  for (const char* n : names) {
    cv::FileNode node = fs[n];
    if (!node.empty()) {
      // cv::read allocates rows x cols before reading the data: refuse sizes no
      // calibration matrix has (found by fuzzing: a mangled "rows" asked for 17 GB).
      // Thrown as std::invalid_argument, reported as "<path>: malformed calibration file: ...".
      if (node.isMap()) {
        const cv::FileNode r = node["rows"], c = node["cols"];
        if (!r.isInt() || !c.isInt() || static_cast<int>(r) < 1 || static_cast<int>(c) < 1 ||
            static_cast<int>(r) > 16 || static_cast<int>(c) > 16 ||
            static_cast<int>(r) * static_cast<int>(c) > 16)
          throw std::invalid_argument(
              std::string(n) + ": a calibration matrix needs integer rows and cols, at most 16 elements");
      }
      cv::Mat m;
      node >> m;
      if (found) *found = n;
      return m;
    }
  }
  return {};
}

cv::Matx33d toMatx33(const cv::Mat& m, const std::string& path, const std::string& name) {
  if (m.rows != 3 || m.cols != 3) throw InputError(path, name + ": must be a 3x3 matrix");
  cv::Mat d;
  m.convertTo(d, CV_64F);
  return cv::Matx33d(d.ptr<double>());
}

/// OpenCV 4.6's XML reader dereferences null on a tag cut short after an attribute's '='
/// (found by fuzzing): XML text is checked for unterminated tags and unquoted attribute
/// values first. Comments are skipped.
void checkXmlTags(const std::string& text, const std::string& path) {
  auto bad = [&path](const std::string& what) {
    return InputError(path, "malformed calibration file: " + what);
  };
  for (std::size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i)) {
    if (text.compare(i, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", i + 4);
      if (end == std::string::npos) throw bad("unterminated XML comment");
      i = end + 3;
      continue;
    }
    std::size_t j = i + 1;
    for (; j < text.size() && text[j] != '>'; ++j) {
      if (text[j] != '=') continue;
      std::size_t k = j + 1;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
      if (k >= text.size() || (text[k] != '"' && text[k] != '\''))
        throw bad("XML attribute without a quoted value");
      const std::size_t close = text.find(text[k], k + 1);
      if (close == std::string::npos) throw bad("unterminated XML attribute value");
      j = close;
    }
    if (j >= text.size()) throw bad("unterminated XML tag");
    i = j + 1;
  }
}

/// Opens an OpenCV FileStorage calibration (XML checked first, see checkXmlTags); every parser
/// failure becomes an InputError naming the file. A NUL byte is refused before OpenCV sees the
/// file: OpenCV 4.6's YAML reader loops forever on one (found by fuzzing).
cv::FileStorage openFileStorage(const std::string& path) {
  const std::string text = readTextFile(path);
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos)
    throw InputError(path, "NUL byte at offset " + std::to_string(nul) + ": not a text calibration file");
  if (std::filesystem::path(path).extension() == ".xml" || text.find("<?xml") != std::string::npos)
    checkXmlTags(text, path);
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw InputError(path, "cannot open calibration file");
  } catch (const InputError&) {
    throw;
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("malformed calibration file: ") + e.err);
  } catch (
      const std::exception& e) {  // OpenCV's parser also throws e.g. std::length_error (found by fuzzing)
    throw InputError(path, std::string("malformed calibration file: ") + e.what());
  }
  return fs;
}

/// Both cameras' intrinsics (thesis 4.1.1) from their 3x3 camera matrices, image size and pixel size.
void readIntrinsics(const cv::FileStorage& fs, const std::string& path, StereoCalibration& c) {
  if (fs["image_width"].empty() || fs["image_height"].empty())
    throw InputError(path, "image_width / image_height: missing required field");
  const cv::Size size(static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"]));
  const double pix = fs["pixel_size_m"].empty() ? 7.5e-6 : static_cast<double>(fs["pixel_size_m"]);
  std::string nl, nr;
  cv::Mat kl = readMat(fs, {"left_camera_matrix", "M1", "camera_matrix"}, &nl);
  cv::Mat kr = readMat(fs, {"right_camera_matrix", "M2", "camera_matrix"}, &nr);
  if (kl.empty())
    throw InputError(path, "camera_matrix (or left_camera_matrix / M1): missing required field");
  if (kr.empty()) throw InputError(path, "right_camera_matrix (or M2): missing required field");
  auto intr = [&](const cv::Mat& k, const std::string& n) {
    try {
      return CameraIntrinsics::fromCameraMatrix(toMatx33(k, path, n), size, pix);
    } catch (const ParameterError& e) {
      throw InputError(path, n + ": " + e.what());
    }
  };
  c.left = intr(kl, nl);
  c.right = intr(kr, nr);
}

/// The stereo baseline: `baseline_m`, else |T| of OpenCV's stereoCalibrate (with a warning).
void readBaseline(const cv::FileStorage& fs, const std::string& path, CalibrationFile& out) {
  StereoCalibration& c = out.calibration;
  if (!fs["baseline_m"].empty()) {
    c.baseline_m = static_cast<double>(fs["baseline_m"]);
  } else {
    cv::Mat T = readMat(fs, {"T"}, nullptr);
    if (T.empty()) throw InputError(path, "baseline_m (or T): missing required field");
    if (T.total() != 3) throw InputError(path, "T: must be a 3x1 translation");
    c.baseline_m = cv::norm(T);
    out.warnings.push_back("baseline_m taken as |T| = " + std::to_string(c.baseline_m) +
                           " (T assumed in metres)");
  }
  if (!(c.baseline_m > 0) || !std::isfinite(c.baseline_m))
    throw InputError(path, "baseline_m: must be a finite number > 0");
}

/// The camera mounts: the symmetric head's, replaced by `left_mount` / `right_mount` when given.
void readMounts(const cv::FileStorage& fs, const std::string& path, StereoCalibration& c) {
  const StereoCalibration sym = StereoCalibration::symmetric(c.left, c.baseline_m, 0.0);
  c.left_mount = sym.left_mount;
  c.right_mount = sym.right_mount;
  for (CameraSide s : {CameraSide::Left, CameraSide::Right}) {
    const std::string key = std::string(toString(s)) + "_mount";
    cv::Mat m = readMat(fs, {key.c_str()}, nullptr);
    if (m.empty()) continue;
    if (m.total() != 4) throw InputError(path, key + ": must be [tx_m, ty_m, tz_m, alpha_rad]");
    cv::Mat d;
    m.reshape(1, 4).convertTo(d, CV_64F);
    c.mount(s) = CameraMount{d.at<double>(0), d.at<double>(1), d.at<double>(2), d.at<double>(3)};
  }
}

CalibrationFile readFileStorage(const std::string& path) {
  cv::FileStorage fs = openFileStorage(path);
  CalibrationFile out;
  try {
    if (!fs["format_version"].empty() && static_cast<int>(fs["format_version"]) != kCalibrationFormatVersion)
      throw InputError(path, "format_version: unsupported version " +
                                 std::to_string(static_cast<int>(fs["format_version"])) + " (expected 1)");
    readIntrinsics(fs, path, out.calibration);
    readBaseline(fs, path, out);
    readMounts(fs, path, out.calibration);
    std::string nd;
    for (const char* dn : {"distortion_coefficients", "D1", "D2"}) {
      cv::Mat D = readMat(fs, {dn}, &nd);
      if (!D.empty() && cv::norm(D) > 1e-12)
        out.warnings.push_back(nd + " ignored: the camera model of thesis 4.1.1 neglects lens distortion");
    }
  } catch (const InputError&) {
    throw;
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("malformed calibration file: ") + e.err);
  } catch (const std::exception& e) {
    throw InputError(path, std::string("malformed calibration file: ") + e.what());
  }
  validateFor(out.calibration, path, "");
  return out;
}

void writeFileStorage(const StereoCalibration& c, const std::string& path) {
  const std::string ext = lowerExtension(path);
  try {
    cv::FileStorage fs(".yml",
                       cv::FileStorage::WRITE | cv::FileStorage::MEMORY |
                           (ext == ".xml" ? cv::FileStorage::FORMAT_XML : cv::FileStorage::FORMAT_YAML));
    fs << "format_version" << kCalibrationFormatVersion;
    fs << "image_width" << c.left.width_px << "image_height" << c.left.height_px;
    fs << "pixel_size_m" << c.left.du_m;
    fs << "left_camera_matrix" << cv::Mat(c.left.toCameraMatrix());
    fs << "right_camera_matrix" << cv::Mat(c.right.toCameraMatrix());
    fs << "baseline_m" << c.baseline_m;
    for (CameraSide s : {CameraSide::Left, CameraSide::Right}) {
      const CameraMount& m = c.mount(s);
      fs << (std::string(toString(s)) + "_mount") << cv::Mat(cv::Vec4d(m.tx_m, m.ty_m, m.tz_m, m.alpha_rad));
    }
    writeFileAtomic(path, fs.releaseAndGetString());
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("cannot write calibration: ") + e.err);
  }
}

}  // namespace

nlohmann::json calibrationToJson(const StereoCalibration& c) {
  nlohmann::json j;
  j["format"] = "gw-stereo-calibration";
  j["version"] = kCalibrationFormatVersion;
  j["baseline_m"] = c.baseline_m;
  j["left"] = {{"intrinsics", intrinsicsToJson(c.left)}, {"mount", mountToJson(c.left_mount)}};
  j["right"] = {{"intrinsics", intrinsicsToJson(c.right)}, {"mount", mountToJson(c.right_mount)}};
  return j;
}

StereoCalibration calibrationFromJson(const nlohmann::json& j, const std::string& path,
                                      const std::string& field) {
  const JsonFields root(j, path, field);
  // "landmark": the landmark segment section, read by target/landmark.hpp.
  root.rejectUnknown(
      {"format", "version", "description", "baseline_m", "setback_m", "left", "right", "landmark"});
  if (root.has("format") && root.text("format") != "gw-stereo-calibration")
    root.fail("format", "expected \"gw-stereo-calibration\" (got \"" + root.text("format") + "\")");
  if (root.has("version")) {
    const int v = root.integer("version", 0, 1000000);
    if (v != kCalibrationFormatVersion)
      root.fail("version", "unsupported version " + std::to_string(v) + " (this build reads version 1)");
  }
  StereoCalibration c;
  c.baseline_m = root.numberIn("baseline_m", 1e-6, 100.0);
  const double setback = root.number("setback_m", 0.0);
  const JsonFields left = root.object("left");
  left.rejectUnknown({"intrinsics", "camera_matrix", "width_px", "height_px", "pixel_size_m", "mount"});
  c.left = intrinsicsFromCamera(left);
  std::optional<JsonFields> right;
  if (root.has("right")) {
    right.emplace(root.object("right"));
    right->rejectUnknown({"intrinsics", "camera_matrix", "width_px", "height_px", "pixel_size_m", "mount"});
    c.right = intrinsicsFromCamera(*right);
  } else {
    c.right = c.left;
  }
  const StereoCalibration sym = StereoCalibration::symmetric(c.left, c.baseline_m, setback);
  c.left_mount = left.has("mount") ? mountFromJson(left.object("mount")) : sym.left_mount;
  c.right_mount = right && right->has("mount") ? mountFromJson(right->object("mount")) : sym.right_mount;
  validateFor(c, path, field);
  return c;
}

CalibrationFile readCalibrationFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (!std::filesystem::exists(path)) throw InputError(path, "calibration file does not exist");
  if (isFileStorageExt(ext)) return readFileStorage(path);
  if (ext != ".json")
    throw InputError(
        path, "unsupported calibration file extension \"" + ext + "\" (use .json, .yml, .yaml or .xml)");
  CalibrationFile out;
  out.calibration = calibrationFromJson(readJsonFile(path), path);
  return out;
}

StereoCalibration loadCalibration(const std::string& path) { return readCalibrationFile(path).calibration; }

void saveCalibration(const StereoCalibration& calib, const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (isFileStorageExt(ext)) return writeFileStorage(calib, path);
  if (ext != ".json")
    throw InputError(
        path, "unsupported calibration file extension \"" + ext + "\" (use .json, .yml, .yaml or .xml)");
  writeFileAtomic(path, calibrationToJson(calib).dump(2) + "\n");
}

}  // namespace gw
