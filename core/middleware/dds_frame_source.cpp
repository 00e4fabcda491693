#include "middleware/dds_frame_source.hpp"

#include "middleware/dds_security.hpp"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "middleware/port_codecs.hpp"
#include "middleware/ros_names.hpp"
#include "sources/open_source.hpp"

namespace gw::dds {

DdsFrameSource::DdsFrameSource(std::shared_ptr<Participant> p, const std::string& left_topic,
                               const std::string& right_topic, double timeout_s)
    : participant_(std::move(p)),
      left_(*participant_, &sensor_msgs_msg_dds__Image__desc, left_topic, QosProfile::SensorData),
      right_(*participant_, &sensor_msgs_msg_dds__Image__desc, right_topic, QosProfile::SensorData),
      timeout_s_(timeout_s) {}

std::unique_ptr<DdsFrameSource> DdsFrameSource::fromSpec(const std::string& spec, double timeout_s) {
  const std::string body = spec.rfind("dds:", 0) == 0 ? spec.substr(4) : spec;
  const auto comma = body.find(',');
  if (comma == std::string::npos || body.find(',', comma + 1) != std::string::npos)
    throw InputError(spec, "expected dds:LEFT_TOPIC,RIGHT_TOPIC (e.g. dds:/left/image_raw,/right/image_raw)");
  std::string lt, rt;
  try {
    lt = rosTopic(body.substr(0, comma));
    rt = rosTopic(body.substr(comma + 1));
  } catch (const DdsError& e) {
    throw InputError(spec, e.what());
  }
  useLocalConfigUnlessSet();
  // DDS Security from ROS 2's environment (ROS_SECURITY_*; grasp-cli track --keystore sets it).
  const LinkSecurity sec = LinkSecurity::prepare(securityFromEnvironment());
  auto src =
      std::make_unique<DdsFrameSource>(std::make_shared<Participant>(rosDomainId(), sec), lt, rt, timeout_s);
  src->setSecurityText(sec.description());
  return src;
}

std::string DdsFrameSource::description() const {
  return "DDS images " + left_.topic() + " + " + right_.topic() + " (domain " +
         std::to_string(participant_->domain()) + (security_text_.empty() ? "" : "; " + security_text_) + ")";
}

void DdsFrameSource::takeInto(Reader& r, std::deque<Stamped>& q, std::string& error) {
  r.take([&](const void* sample, const dds_sample_info_t&) {
    const auto& m = *static_cast<const ImageMsg*>(sample);
    try {
      cv::Mat img = fromMsg(m);
      if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2GRAY);
      q.push_back({toSeconds(m.header.stamp), img});
    } catch (const DdsError& e) {
      error = r.topic() + ": " + e.what();
    }
  });
}

std::optional<StereoFrame> DdsFrameSource::pair() {
  for (auto* q : {&lq_, &rq_})
    while (q->size() > 16) {  // the other camera is silent: do not pile up
      q->pop_front();
      ++dropped_;
    }
  // Both queues are in stamp order (one writer each): match the oldest common stamp.
  while (!lq_.empty() && !rq_.empty()) {
    const double dl = lq_.front().t_s, dr = rq_.front().t_s;
    if (std::abs(dl - dr) <= 1e-6 && paired_ > 0 && std::abs(dl - last_stamp_s_) <= 1e-6) {
      lq_.pop_front();  // the pair already given, sent again (a lockstep robot resends)
      rq_.pop_front();
      ++duplicates_;
      continue;
    }
    if (std::abs(dl - dr) <= 1e-6) {
      StereoFrame f;
      f.index = index_++;
      f.time_s = dl;
      f.left = lq_.front().image;
      f.right = rq_.front().image;
      f.left_name = left_.topic();
      f.right_name = right_.topic();
      lq_.pop_front();
      rq_.pop_front();
      last_stamp_s_ = dl;
      ++paired_;
      return f;
    }
    ++dropped_;
    (dl < dr ? lq_ : rq_).pop_front();  // its partner was lost: drop it
  }
  return std::nullopt;
}

std::optional<StereoFrame> DdsFrameSource::next() {
  using Clock = std::chrono::steady_clock;
  const auto t_end = Clock::now() + std::chrono::duration<double>(timeout_s_);
  for (;;) {
    takeInto(left_, lq_, error_);
    takeInto(right_, rq_, error_);
    if (auto f = pair()) return f;
    const double left_s = std::chrono::duration<double>(t_end - Clock::now()).count();
    if (left_s <= 0) break;
    (lq_.empty() ? left_ : right_).waitForData(std::min(left_s, 0.05));
  }
  StereoFrame f;
  f.index = index_;
  f.time_s = last_stamp_s_;
  f.left_name = left_.topic();
  f.right_name = right_.topic();
  f.errors.push_back("no stereo pair on " + left_.topic() + " + " + right_.topic() + " within " +
                     std::to_string(timeout_s_) + " s" + (error_.empty() ? "" : " (" + error_ + ")"));
  return f;
}

void DdsFrameSource::rewind() {
  lq_.clear();
  rq_.clear();
  index_ = 0;
}

void registerDdsSource() {
  registerSourceScheme("dds", [](const std::string& spec) -> std::unique_ptr<FrameSource> {
    return DdsFrameSource::fromSpec(spec);
  });
}

}  // namespace gw::dds
