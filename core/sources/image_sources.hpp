#pragma once
// Real image sources (thesis 4.1; SPEC 2: "sources: simulated scene (default),
// stereo image-sequence folders, video files, live cameras"), all FrameSource.
//
// Every image is delivered as 8-bit gray (colour converted with
// cv::COLOR_BGR2GRAY, 16-bit scaled by 1/256 -- cv::IMREAD_GRAYSCALE); a colour
// file of a mono source (single image, mono folder) also as its 8-bit BGR image
// (StereoFrame::left_colour; a second decode of the file).
// A broken frame is never an exception: it is a StereoFrame whose `errors`
// say what is wrong ("right image missing", "cannot read left/000012.png",
// "left 640x480 and right 320x240 differ"), with `left` empty when the frame
// is unusable; the next frame is read as usual.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>  // the class; its code is the videoio plugin (common/opencv_io.hpp)

#include "architecture/frame_source.hpp"

namespace gw {

/// Image files of a folder in natural file-name order ("f2" before "f10"; for
/// zero-padded names this is plain alphabetical order). Extensions: png, jpg,
/// jpeg, bmp, tif, tiff, pgm, ppm, pnm, webp, gif (case-insensitive; read by
/// common/image_file.hpp).
std::vector<std::string> listImageFiles(const std::string& folder);
/// True for the extensions above.
bool isImageFile(const std::string& path);
bool isVideoFile(const std::string& path);  ///< avi mp4 mkv mov mpg mpeg webm m4v wmv

/// Optional side files of a sequence folder, read by the sequence sources:
///   poses.csv             ground-truth poses (sources/pose_csv.hpp) -> StereoFrame::wMe_truth, time_s
///   calibration.json/.yml/.yaml/.xml   -> calibration()
struct SequenceSideFiles {
  std::string poses_csv;
  std::string calibration;
};
SequenceSideFiles findSideFiles(const std::string& folder);

/// A stereo sequence: FOLDER/left/ and FOLDER/right/ hold the frames. Left and
/// right files are paired by file stem (left/000003.png with right/000003.png);
/// if no stem matches at all, by position in file-name order. A stem present
/// on one side only is a frame with an error ("right image missing").
class StereoSequenceSource : public FrameSource {
 public:
  /// InputError if the folder or its left/ subfolder is missing or holds no image.
  /// `frame_interval_s` sets time_s when there is no poses.csv.
  explicit StereoSequenceSource(const std::string& folder, double frame_interval_s = 0.04);

  std::string description() const override { return "stereo sequence " + folder_; }
  bool isStereo() const override { return true; }
  int frameCount() const override { return static_cast<int>(pairs_.size()); }
  std::optional<StereoFrame> next() override;
  bool seekable() const override { return true; }
  std::optional<StereoFrame> frame(int index) override;
  void rewind() override { index_ = 0; }
  std::optional<StereoCalibration> calibration() const override { return calibration_; }
  /// Problems found when opening (e.g. a bad calibration file, ignored).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  struct Pair {
    std::string left, right;  ///< full paths, "" when missing
  };
  std::string folder_;
  std::vector<Pair> pairs_;
  std::vector<std::optional<Eigen::Isometry3d>> poses_;
  std::vector<double> times_;
  std::optional<StereoCalibration> calibration_;
  std::vector<std::string> warnings_;
  int index_ = 0;
};

/// A mono sequence: the images of one folder in file-name order.
class MonoSequenceSource : public FrameSource {
 public:
  explicit MonoSequenceSource(const std::string& folder, double frame_interval_s = 0.04);
  std::string description() const override { return "image sequence " + folder_; }
  bool isStereo() const override { return false; }
  int frameCount() const override { return static_cast<int>(files_.size()); }
  std::optional<StereoFrame> next() override;
  bool seekable() const override { return true; }
  std::optional<StereoFrame> frame(int index) override;
  void rewind() override { index_ = 0; }
  std::optional<StereoCalibration> calibration() const override { return calibration_; }

 private:
  std::string folder_;
  std::vector<std::string> files_;
  std::vector<std::optional<Eigen::Isometry3d>> poses_;
  std::vector<double> times_;
  std::optional<StereoCalibration> calibration_;
  int index_ = 0;
};

/// One still image as a one-frame mono source. InputError if unreadable.
class SingleImageSource : public FrameSource {
 public:
  explicit SingleImageSource(const std::string& path);
  std::string description() const override { return "image " + path_; }
  bool isStereo() const override { return false; }
  int frameCount() const override { return 1; }
  std::optional<StereoFrame> next() override;
  bool seekable() const override { return true; }
  std::optional<StereoFrame> frame(int index) override;
  void rewind() override { index_ = 0; }

 private:
  std::string path_;
  cv::Mat gray_;
  cv::Mat colour_;  ///< BGR of a colour file (StereoFrame::left_colour), else empty
  int index_ = 0;
};

/// A video file through cv::VideoCapture (mono). InputError if it cannot be opened.
class VideoFileSource : public FrameSource {
 public:
  explicit VideoFileSource(const std::string& path);
  std::string description() const override { return "video " + path_; }
  bool isStereo() const override { return false; }
  int frameCount() const override { return count_; }
  std::optional<StereoFrame> next() override;
  bool seekable() const override { return true; }
  std::optional<StereoFrame> frame(int index) override;
  void rewind() override;

 private:
  std::string path_;
  std::unique_ptr<cv::VideoCapture> cap_;  ///< from newVideoCapture()
  int count_ = -1;
  int index_ = 0;
  double fps_ = 25.0;
};

/// Live camera(s) by device index: one index = mono, two = stereo (grabbed
/// back to back, then retrieved, to be as simultaneous as the driver allows).
/// InputError if a device cannot be opened. A failed grab is a frame with an error.
class CameraSource : public FrameSource {
 public:
  explicit CameraSource(std::vector<int> devices);
  std::string description() const override;
  bool isStereo() const override { return caps_.size() == 2; }
  int frameCount() const override { return -1; }
  std::optional<StereoFrame> next() override;
  void rewind() override { index_ = 0; }

 private:
  std::vector<int> devices_;
  std::vector<std::unique_ptr<cv::VideoCapture>> caps_;
  int index_ = 0;
  double start_s_ = -1;
};

}  // namespace gw
