#pragma once
// A stereo pair from two ROS 2 image topics (sensor_msgs/Image mono8 / bgr8 / rgb8),
// read with best-effort readers as ROS 2 camera drivers publish (SensorData QoS).
//
// Pairing: a left and a right image whose header.stamp are equal (to 1 microsecond)
// form a frame; a frame's time_s is that stamp (s). Images that cannot be paired
// are dropped once a newer pair exists. Colour images are converted to gray.
//
// Spec for openSource(): "dds:LEFT_TOPIC,RIGHT_TOPIC" with ROS names, e.g.
// "dds:/left/image_raw,/right/image_raw" (DDS topics rt/left/image_raw ...),
// domain ROS_DOMAIN_ID (default 0).
#include <deque>
#include <memory>
#include <string>

#include "architecture/frame_source.hpp"
#include "middleware/dds_entity.hpp"

namespace gw::dds {

class DdsFrameSource : public FrameSource {
 public:
  /// `left_topic`, `right_topic`: DDS names ("rt/left/image_raw"). next() waits at most `timeout_s`.
  DdsFrameSource(std::shared_ptr<Participant> p, const std::string& left_topic,
                 const std::string& right_topic, double timeout_s = 2.0);
  /// From "dds:/left/image_raw,/right/image_raw" (ROS names). InputError naming the spec when malformed.
  static std::unique_ptr<DdsFrameSource> fromSpec(const std::string& spec, double timeout_s = 2.0);

  /// "DDS images L + R (domain N; <security>)"; the security part once setSecurityText() gave it.
  std::string description() const override;
  void setSecurityText(std::string text) { security_text_ = std::move(text); }
  bool isStereo() const override { return true; }
  int frameCount() const override { return -1; }
  /// The next pair, or, after timeout_s without one, a frame with an error and no image
  /// (the source goes on; a controller decides what a missing frame means).
  std::optional<StereoFrame> next() override;
  /// A live source cannot rewind: forgets the images received so far.
  void rewind() override;

  void setTimeout(double timeout_s) { timeout_s_ = timeout_s; }
  double lastStampS() const { return last_stamp_s_; }  ///< stamp of the last frame delivered (s)
  long framesPaired() const { return paired_; }
  long imagesDropped() const { return dropped_; }
  /// Pairs dropped because they repeat the last pair's stamp (a lockstep robot resends).
  long pairsRepeated() const { return duplicates_; }

 private:
  struct Stamped {
    double t_s;
    cv::Mat image;
  };
  void takeInto(Reader& r, std::deque<Stamped>& q, std::string& error);
  std::optional<StereoFrame> pair();

  std::shared_ptr<Participant> participant_;
  Reader left_, right_;
  double timeout_s_;
  std::deque<Stamped> lq_, rq_;
  std::string error_, security_text_;
  double last_stamp_s_ = 0;
  long paired_ = 0, dropped_ = 0, duplicates_ = 0;
  int index_ = 0;
};

/// Makes openSource() accept "dds:..." specs (call once at program start).
void registerDdsSource();

}  // namespace gw::dds
