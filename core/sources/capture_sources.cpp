// The sources that read through cv::VideoCapture: a video file and live cameras
// (declared in sources/image_sources.hpp with the file sources).
#include <chrono>
#include <cmath>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/opencv_io.hpp"
#include "sources/image_sources.hpp"

namespace fs = std::filesystem;

namespace gw {

namespace {

/// The 8-bit gray image of a decoded frame: colour through cv::cvtColor's luma, 16-bit scaled
/// by 1/256, other depths converted; empty for an empty frame.
cv::Mat asGray8(const cv::Mat& img) {
  if (img.empty()) return {};
  cv::Mat g = img;
  if (g.channels() == 3)
    cv::cvtColor(g, g, cv::COLOR_BGR2GRAY);
  else if (g.channels() == 4)
    cv::cvtColor(g, g, cv::COLOR_BGRA2GRAY);
  if (g.depth() == CV_16U)
    g.convertTo(g, CV_8U, 1.0 / 256);
  else if (g.depth() != CV_8U)
    g.convertTo(g, CV_8U);
  return g;
}

}  // namespace

// ---------------------------------------------------------------- video

VideoFileSource::VideoFileSource(const std::string& path) : path_(path) {
  if (!fs::is_regular_file(path)) throw InputError(path, "video file does not exist");
  bool ok = false;
  try {
    cap_ = newVideoCapture();  // loads the videoio plugin (common/opencv_io.hpp)
    ok = cap_->open(path);
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("cannot open video: ") + e.err);
  } catch (const Error& e) {
    throw InputError(path, e.what());
  }
  if (!ok || !cap_->isOpened()) throw InputError(path, "cannot open video (unsupported format or codec)");
  const double n = cap_->get(cv::CAP_PROP_FRAME_COUNT);
  count_ = n > 0 ? static_cast<int>(n) : -1;
  const double fps = cap_->get(cv::CAP_PROP_FPS);
  if (fps > 0 && std::isfinite(fps)) fps_ = fps;
}

std::optional<StereoFrame> VideoFileSource::next() {
  cv::Mat img;
  bool ok = false;
  try {
    ok = cap_->read(img);
  } catch (const cv::Exception& e) {
    StereoFrame f;
    f.index = index_++;
    f.left_name = path_;
    f.errors.push_back(std::string("cannot decode frame: ") + e.err);
    return f;
  }
  if (!ok || img.empty()) {
    if (count_ < 0 || index_ >= count_) return std::nullopt;
    // The container announced more frames than could be decoded: report, then end.
    StereoFrame f;
    f.index = index_;
    f.left_name = path_;
    f.errors.push_back("cannot decode frame " + std::to_string(index_) + " of " + std::to_string(count_));
    count_ = index_;
    return f;
  }
  StereoFrame f;
  f.index = index_++;
  f.time_s = f.index / fps_;
  f.left = asGray8(img);
  f.left_name = path_ + " #" + std::to_string(f.index);
  return f;
}

std::optional<StereoFrame> VideoFileSource::frame(int index) {
  if (index < 0 || (count_ >= 0 && index >= count_)) return std::nullopt;
  if (index != index_) {
    cap_->set(cv::CAP_PROP_POS_FRAMES, index);
    index_ = index;
  }
  return next();
}

void VideoFileSource::rewind() {
  cap_->set(cv::CAP_PROP_POS_FRAMES, 0);
  index_ = 0;
}

// ---------------------------------------------------------------- cameras

CameraSource::CameraSource(std::vector<int> devices) : devices_(std::move(devices)) {
  if (devices_.empty() || devices_.size() > 2)
    throw InputError("camera", "give one (mono) or two (stereo) device indices");
  for (int d : devices_) {
    std::unique_ptr<cv::VideoCapture> cap;
    bool ok = false;
    try {
      cap = newVideoCapture();
      ok = cap->open(d);
    } catch (const cv::Exception&) {
      ok = false;
    } catch (const Error& e) {
      throw InputError("camera:" + std::to_string(d), e.what());
    }
    if (!ok || !cap->isOpened())
      throw InputError("camera:" + std::to_string(d), "cannot open camera device " + std::to_string(d));
    caps_.push_back(std::move(cap));
  }
}

std::string CameraSource::description() const {
  std::string s = devices_.size() == 2 ? "stereo cameras " : "camera ";
  for (std::size_t i = 0; i < devices_.size(); ++i) s += (i ? "," : "") + std::to_string(devices_[i]);
  return s;
}

std::optional<StereoFrame> CameraSource::next() {
  StereoFrame f;
  f.index = index_++;
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (start_s_ < 0) start_s_ = now;
  f.time_s = now - start_s_;
  bool grabbed[2] = {false, false};
  for (std::size_t i = 0; i < caps_.size(); ++i) grabbed[i] = caps_[i]->grab();
  for (std::size_t i = 0; i < caps_.size(); ++i) {
    const std::string name = "camera " + std::to_string(devices_[i]);
    (i == 0 ? f.left_name : f.right_name) = name;
    cv::Mat img;
    if (!grabbed[i] || !caps_[i]->retrieve(img) || img.empty()) {
      f.errors.push_back("cannot grab a frame from " + name);
      continue;
    }
    (i == 0 ? f.left : f.right) = asGray8(img);
  }
  if (!f.left.empty() && !f.right.empty() && f.left.size() != f.right.size()) {
    f.errors.push_back("left and right camera image sizes differ (right image dropped)");
    f.right.release();
  }
  return f;
}

}  // namespace gw
