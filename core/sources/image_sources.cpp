#include "sources/image_sources.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "common/image_file.hpp"
#include "common/opencv_io.hpp"
#include "sources/pose_csv.hpp"

namespace fs = std::filesystem;

namespace gw {

namespace {

std::string lowerExt(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Natural order: digit runs compare by value.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string da = a.substr(i, i2 - i), db = b.substr(j, j2 - j);
      da.erase(0, std::min(da.find_first_not_of('0'), da.size()));
      db.erase(0, std::min(db.find_first_not_of('0'), db.size()));
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = i2, j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return a < b;
}

// Reads one image as gray; on failure returns empty and appends an error.
cv::Mat readGray(const std::string& path, const char* which, std::vector<std::string>& errors) {
  try {
    return readImageFile(path, ImageReadMode::Gray8);
  } catch (const InputError& e) {
    errors.push_back(std::string("cannot read ") + which + " image " + e.what());
  }
  return {};
}

/// The 8-bit BGR image of a colour image `m` as read unchanged (BGRA: alpha dropped); empty for
/// gray or 16-bit images.
cv::Mat colourOf(cv::Mat m) {
  if (m.depth() != CV_8U || (m.channels() != 3 && m.channels() != 4)) return {};
  if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2BGR);
  return m;
}

/// A mono frame's images: `gray` as readGray() gives it (errors appended on failure) and, for a
/// colour file, `colour` (StereoFrame::left_colour). An 8-bit gray file is decoded once.
void readGrayAndColour(const std::string& path, std::vector<std::string>& errors, cv::Mat& gray,
                       cv::Mat& colour) {
  cv::Mat m;
  try {
    m = readImageFile(path, ImageReadMode::Unchanged);
  } catch (const InputError&) {
  }
  colour = colourOf(m);
  if (colour.empty() && !m.empty() && m.type() == CV_8UC1)
    gray = m;  // the same pixels as the gray read
  else
    gray = readGray(path, "", errors);
}

void loadSideFiles(const std::string& folder, std::size_t frames, double dt,
                   std::vector<std::optional<Eigen::Isometry3d>>& poses, std::vector<double>& times,
                   std::optional<StereoCalibration>& calib, std::vector<std::string>* warnings) {
  poses.assign(frames, std::nullopt);
  times.resize(frames);
  for (std::size_t i = 0; i < frames; ++i) times[i] = static_cast<double>(i) * dt;
  const SequenceSideFiles side = findSideFiles(folder);
  if (!side.poses_csv.empty()) {
    try {
      for (const PoseRecord& r : readPoseCsv(side.poses_csv)) {
        if (r.frame < 0 || static_cast<std::size_t>(r.frame) >= frames) continue;
        poses[r.frame] = r.wMe;
        times[r.frame] = r.time_s;
      }
    } catch (const InputError& e) {
      if (warnings) warnings->push_back(std::string("poses ignored: ") + e.what());
    }
  }
  if (!side.calibration.empty()) {
    try {
      calib = loadCalibration(side.calibration);
    } catch (const InputError& e) {
      if (warnings) warnings->push_back(std::string("calibration ignored: ") + e.what());
    }
  }
}

}  // namespace

bool isImageFile(const std::string& path) {
  static const std::set<std::string> ext{".png", ".jpg", ".jpeg", ".bmp",  ".tif", ".tiff",
                                         ".pgm", ".ppm", ".pnm",  ".webp", ".gif"};
  return ext.count(lowerExt(path)) > 0;
}

bool isVideoFile(const std::string& path) {
  static const std::set<std::string> ext{".avi",  ".mp4",  ".mkv", ".mov", ".mpg",
                                         ".mpeg", ".webm", ".m4v", ".wmv"};
  return ext.count(lowerExt(path)) > 0;
}

std::vector<std::string> listImageFiles(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file() && isImageFile(e.path().string())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end(), naturalLess);
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back((fs::path(folder) / n).string());
  return out;
}

SequenceSideFiles findSideFiles(const std::string& folder) {
  SequenceSideFiles s;
  if (fs::is_regular_file(fs::path(folder) / "poses.csv"))
    s.poses_csv = (fs::path(folder) / "poses.csv").string();
  for (const char* n : {"calibration.json", "calibration.yml", "calibration.yaml", "calibration.xml"})
    if (fs::is_regular_file(fs::path(folder) / n)) {
      s.calibration = (fs::path(folder) / n).string();
      break;
    }
  return s;
}

// ---------------------------------------------------------------- stereo folder

StereoSequenceSource::StereoSequenceSource(const std::string& folder, double dt) : folder_(folder) {
  if (!fs::is_directory(folder)) throw InputError(folder, "not a folder");
  const fs::path lp = fs::path(folder) / "left", rp = fs::path(folder) / "right";
  if (!fs::is_directory(lp))
    throw InputError(folder, "no left/ subfolder (a stereo sequence needs left/ and right/)");
  const auto lf = listImageFiles(lp.string());
  const auto rf = fs::is_directory(rp) ? listImageFiles(rp.string()) : std::vector<std::string>{};
  if (lf.empty()) throw InputError(lp.string(), "no image files");
  if (rf.empty()) warnings_.push_back("no right images: every frame will report a missing right image");
  std::map<std::string, std::string, bool (*)(const std::string&, const std::string&)> lmap(naturalLess),
      rmap(naturalLess);
  for (const auto& f : lf) lmap[fs::path(f).stem().string()] = f;
  for (const auto& f : rf) rmap[fs::path(f).stem().string()] = f;
  bool any_match = false;
  for (const auto& [stem, f] : lmap) any_match = any_match || rmap.count(stem);
  if (any_match || rf.empty()) {
    std::set<std::string, bool (*)(const std::string&, const std::string&)> stems(naturalLess);
    for (const auto& [s, f] : lmap) stems.insert(s);
    for (const auto& [s, f] : rmap) stems.insert(s);
    for (const auto& s : stems)
      pairs_.push_back({lmap.count(s) ? lmap[s] : "", rmap.count(s) ? rmap[s] : ""});
  } else {
    warnings_.push_back("left and right file names differ: pairing by position");
    for (std::size_t i = 0; i < std::max(lf.size(), rf.size()); ++i)
      pairs_.push_back({i < lf.size() ? lf[i] : "", i < rf.size() ? rf[i] : ""});
  }
  loadSideFiles(folder, pairs_.size(), dt, poses_, times_, calibration_, &warnings_);
}

std::optional<StereoFrame> StereoSequenceSource::frame(int index) {
  if (index < 0 || index >= frameCount()) return std::nullopt;
  const Pair& p = pairs_[index];
  StereoFrame f;
  f.index = index;
  f.time_s = times_[index];
  f.wMe_truth = poses_[index];
  f.left_name = p.left.empty() ? "(missing)" : p.left;
  f.right_name = p.right.empty() ? "(missing)" : p.right;
  if (p.left.empty()) {
    f.errors.push_back("left image missing for frame " + std::to_string(index) + " (right: " + p.right + ")");
  } else {
    f.left = readGray(p.left, "left", f.errors);
  }
  if (p.right.empty()) {
    f.errors.push_back("right image missing for frame " + std::to_string(index) + " (left: " + p.left + ")");
  } else {
    f.right = readGray(p.right, "right", f.errors);
  }
  if (!f.left.empty() && !f.right.empty() && f.left.size() != f.right.size()) {
    f.errors.push_back("left " + std::to_string(f.left.cols) + "x" + std::to_string(f.left.rows) +
                       " and right " + std::to_string(f.right.cols) + "x" + std::to_string(f.right.rows) +
                       " image sizes differ (right image dropped)");
    f.right.release();
  }
  return f;
}

std::optional<StereoFrame> StereoSequenceSource::next() {
  if (index_ >= frameCount()) return std::nullopt;
  return frame(index_++);
}

// ---------------------------------------------------------------- mono folder

MonoSequenceSource::MonoSequenceSource(const std::string& folder, double dt) : folder_(folder) {
  if (!fs::is_directory(folder)) throw InputError(folder, "not a folder");
  files_ = listImageFiles(folder);
  if (files_.empty()) throw InputError(folder, "no image files (png, jpg, bmp, tif, pgm, ppm, webp, gif)");
  loadSideFiles(folder, files_.size(), dt, poses_, times_, calibration_, nullptr);
}

std::optional<StereoFrame> MonoSequenceSource::frame(int index) {
  if (index < 0 || index >= frameCount()) return std::nullopt;
  StereoFrame f;
  f.index = index;
  f.time_s = times_[index];
  f.wMe_truth = poses_[index];
  f.left_name = files_[index];
  readGrayAndColour(files_[index], f.errors, f.left, f.left_colour);
  return f;
}

std::optional<StereoFrame> MonoSequenceSource::next() {
  if (index_ >= frameCount()) return std::nullopt;
  return frame(index_++);
}

// ---------------------------------------------------------------- single image

SingleImageSource::SingleImageSource(const std::string& path) : path_(path) {
  try {
    gray_ = readImageFile(path, ImageReadMode::Gray8);
  } catch (const InputError& e) {  // "PATH: problem" -> "PATH: cannot read image: problem"
    const std::string what = e.what(), prefix = path + ": ";
    throw InputError(
        path, "cannot read image: " + (what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what));
  }
  colour_ = colourOf(readImageFile(path, ImageReadMode::Unchanged));
}

std::optional<StereoFrame> SingleImageSource::frame(int index) {
  if (index != 0) return std::nullopt;
  StereoFrame f;
  f.left = gray_;
  f.left_colour = colour_;
  f.left_name = path_;
  return f;
}

std::optional<StereoFrame> SingleImageSource::next() {
  if (index_ >= 1) return std::nullopt;
  return frame(index_++);
}

}  // namespace gw
