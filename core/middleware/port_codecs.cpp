#include "middleware/port_codecs.hpp"

#include <cstring>
#include <map>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "middleware/ros_names.hpp"

namespace gw::dds {
namespace {

template <class Msg>
void setHeader(Holder<Msg>& h, double stamp_s, const std::string& frame_id) {
  h.frame_id = frame_id;
  h.msg.header.stamp = toTime(stamp_s);
  h.msg.header.frame_id = h.frame_id.data();
}
char* text(std::string& s) { return s.data(); }

}  // namespace

Holder<TwistStampedMsg> toMsg(const VelocityScrew& eV, double stamp_s, const std::string& frame_id) {
  Holder<TwistStampedMsg> h;
  setHeader(h, stamp_s, frame_id);
  h.msg.twist.linear = {eV.v_mps.x(), eV.v_mps.y(), eV.v_mps.z()};
  h.msg.twist.angular = {eV.w_radps.x(), eV.w_radps.y(), eV.w_radps.z()};
  return h;
}

VelocityScrew fromMsg(const TwistStampedMsg& m) {
  VelocityScrew v;
  v.v_mps = {m.twist.linear.x, m.twist.linear.y, m.twist.linear.z};
  v.w_radps = {m.twist.angular.x, m.twist.angular.y, m.twist.angular.z};
  return v;
}

Holder<PoseStampedMsg> toMsg(const Eigen::Isometry3d& wMe, double stamp_s, const std::string& frame_id) {
  Holder<PoseStampedMsg> h;
  setHeader(h, stamp_s, frame_id);
  const Eigen::Vector3d t = wMe.translation();
  const Eigen::Quaterniond q(wMe.linear());
  h.msg.pose.position = {t.x(), t.y(), t.z()};
  h.msg.pose.orientation = {q.x(), q.y(), q.z(), q.w()};
  return h;
}

Eigen::Isometry3d fromMsg(const PoseStampedMsg& m) {
  const auto& o = m.pose.orientation;
  Eigen::Quaterniond q(o.w, o.x, o.y, o.z);
  if (!(q.norm() > 1e-9)) throw DdsError("PoseStamped with a zero quaternion");
  Eigen::Isometry3d wMe = Eigen::Isometry3d::Identity();
  wMe.linear() = q.normalized().toRotationMatrix();
  wMe.translation() = Eigen::Vector3d(m.pose.position.x, m.pose.position.y, m.pose.position.z);
  return wMe;
}

Holder<ImageMsg> toMsg(const cv::Mat& image, double stamp_s, const std::string& frame_id) {
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
    throw DdsError("image of OpenCV type " + std::to_string(image.type()) +
                   ": only 8-bit gray or BGR is sent");
  Holder<ImageMsg> h;
  setHeader(h, stamp_s, frame_id);
  h.pixels = image.isContinuous() ? image : image.clone();
  h.text1 = image.channels() == 1 ? "mono8" : "bgr8";
  h.msg.height = static_cast<uint32_t>(image.rows);
  h.msg.width = static_cast<uint32_t>(image.cols);
  h.msg.encoding = text(h.text1);
  h.msg.is_bigendian = 0;
  h.msg.step = static_cast<uint32_t>(image.cols * image.channels());
  const auto n = static_cast<uint32_t>(h.pixels.total() * h.pixels.elemSize());
  h.msg.data = {n, n, h.pixels.data, false};
  return h;
}

cv::Mat fromMsg(const ImageMsg& m) {
  const std::string enc = m.encoding ? m.encoding : "";
  int channels = 0;
  if (enc == "mono8") channels = 1;
  if (enc == "bgr8" || enc == "rgb8") channels = 3;
  if (channels == 0) throw DdsError("image encoding '" + enc + "' is not mono8, bgr8 or rgb8");
  const std::uint64_t row = std::uint64_t(m.width) * channels;
  if (m.step < row)
    throw DdsError("image step " + std::to_string(m.step) + " < width * channels " + std::to_string(row));
  if (std::uint64_t(m.data._length) < std::uint64_t(m.step) * m.height)
    throw DdsError("image data has " + std::to_string(m.data._length) + " bytes < step * height " +
                   std::to_string(std::uint64_t(m.step) * m.height));
  if (m.width == 0 || m.height == 0) return cv::Mat();
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), CV_8UC(channels), m.data._buffer,
                     m.step);
  cv::Mat out;
  if (enc == "rgb8")
    cv::cvtColor(view, out, cv::COLOR_RGB2BGR);
  else
    out = view.clone();
  return out;
}

Holder<GraspPointsMsg> toMsg(const TrackedGrasp& g, double stamp_s, const std::string& frame_id) {
  Holder<GraspPointsMsg> h;
  setHeader(h, stamp_s, frame_id);
  h.text1 = g.status;
  h.text2 = enumName(g.state);
  h.msg.valid = g.valid;
  h.msg.new_grasp = g.new_grasp;
  h.msg.p1 = {g.p1_px.x, g.p1_px.y};
  h.msg.p2 = {g.p2_px.x, g.p2_px.y};
  h.msg.status = text(h.text1);
  h.msg.state = text(h.text2);
  return h;
}

TrackedGrasp fromMsg(const GraspPointsMsg& m) {
  TrackedGrasp g;
  g.valid = m.valid;
  g.new_grasp = m.new_grasp;
  g.p1_px = {m.p1.x_px, m.p1.y_px};
  g.p2_px = {m.p2.x_px, m.p2.y_px};
  g.status = m.status ? m.status : "";
  try {
    g.state = parseEnum<FollowStatus>(m.state ? m.state : "");
  } catch (const ParameterError& e) {
    throw DdsError(std::string("GraspPoints: ") + e.what());
  }
  return g;
}

Holder<GraspTargetMsg> toMsg(const TargetResult& t, double stamp_s, const std::string& frame_id) {
  Holder<GraspTargetMsg> h;
  setHeader(h, stamp_s, frame_id);
  h.text1 = toString(t.status);
  h.text2 = t.message;
  h.msg.status = text(h.text1);
  h.msg.message = text(h.text2);
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d& P = t.target_P_m[c][i];
      h.msg.target_px[2 * c + i] = {t.target_px[c][i].x, t.target_px[c][i].y};
      h.msg.target_m[2 * c + i] = {P.x(), P.y(), P.z()};
    }
  return h;
}

TargetResult fromMsg(const GraspTargetMsg& m) {
  TargetResult t;
  const std::string status = m.status ? m.status : "";
  bool known = false;
  for (TargetStatus s :
       {TargetStatus::Ok, TargetStatus::NoGrasp, TargetStatus::NoCalibration, TargetStatus::NoLandmark,
        TargetStatus::NoObject, TargetStatus::TriangulationFailed, TargetStatus::Infeasible})
    if (status == toString(s)) {
      t.status = s;
      known = true;
    }
  if (!known) throw DdsError("GraspTarget with unknown status '" + status + "'");
  t.message = m.message ? m.message : "";
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) {
      const auto& p = m.target_px[2 * c + i];
      const auto& P = m.target_m[2 * c + i];
      t.target_px[c][i] = {p.x_px, p.y_px};
      t.target_P_m[c][i] = {P.x, P.y, P.z};
    }
  return t;
}

}  // namespace gw::dds
