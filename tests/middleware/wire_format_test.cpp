// The serialized bytes on the wire (XCDR1, little endian, final, no keys) of a known
// TwistStamped and a small Image, as a DDS reader receives them (dds_takecdr), against
// bytes computed independently: by hand from the XCDR1 rules, and with eProsima Fast-CDR.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dds_test_env.hpp"
#include "middleware/dds_entity.hpp"
#include "middleware/port_codecs.hpp"

#ifdef GW_HAVE_FASTCDR
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#endif

namespace {

using namespace gw::dds;
using Bytes = std::vector<unsigned char>;

/// Writes `sample` on `topic` of domain 201 and returns what a reader receives.
Bytes onTheWire(const dds_topic_descriptor_t* type, const std::string& topic, const void* sample) {
  gw::test::useLoopbackDomain(gw::test::domain::kWireFormat);
  Participant p(gw::test::domain::kWireFormat);
  Reader reader(p, type, topic, QosProfile::Commands);
  Writer w(p, type, topic, QosProfile::Commands);
  w.write(sample);
  EXPECT_TRUE(reader.waitForData(5.0)) << "nothing received on " << topic;
  auto all = reader.takeSerialized();
  return all.size() == 1 ? all[0] : Bytes{};
}

/// Little-endian XCDR1 by hand: alignment is relative to the end of the 4-byte header.
struct Cdr1 {
  Bytes b{0x00, 0x01, 0x00, 0x00};  // CDR_LE, options 0
  void align(std::size_t n) {
    while ((b.size() - 4) % n) b.push_back(0);
  }
  template <class T>
  void put(T v) {
    align(sizeof(T));
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    b.insert(b.end(), raw, raw + sizeof(T));
  }
  void str(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size() + 1));
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  }
  /// XCDR1 pads the payload to a multiple of 4; the options' low 2 bits count the padding.
  Bytes finish() {
    const std::size_t pad = (4 - (b.size() % 4)) % 4;
    b.insert(b.end(), pad, 0);
    b[3] = static_cast<unsigned char>(pad);
    return b;
  }
};

const gw::VelocityScrew kScrew = [] {
  gw::VelocityScrew v;
  v.v_mps = {0.01, -0.02, 0.03};
  v.w_radps = {0, 0, -0.25};
  return v;
}();

TEST(WireFormat, TwistStampedMatchesXcdr1ByHand) {
  auto h = toMsg(kScrew, 12.5, "gripper");
  const Bytes got = onTheWire(&geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel", &h.msg);
  Cdr1 c;
  c.put<int32_t>(12);
  c.put<uint32_t>(500000000u);
  c.str("gripper");
  for (double d : {0.01, -0.02, 0.03, 0.0, 0.0, -0.25}) c.put<double>(d);
  EXPECT_EQ(got, c.finish());
  ASSERT_EQ(got.size(), 4u + 8 + 4 + 8 + 4 /*align*/ + 48);
}

TEST(WireFormat, SmallImageMatchesXcdr1ByHand) {
  cv::Mat1b img(2, 3);
  for (int i = 0; i < 6; ++i) img(i / 3, i % 3) = static_cast<unsigned char>(10 * i + 1);
  auto h = toMsg(img, 1.000000001, "left_camera");
  const Bytes got = onTheWire(&sensor_msgs_msg_dds__Image__desc, "rt/left/image_raw", &h.msg);
  Cdr1 c;
  c.put<int32_t>(1);
  c.put<uint32_t>(1u);
  c.str("left_camera");
  c.put<uint32_t>(2);  // height
  c.put<uint32_t>(3);  // width
  c.str("mono8");
  c.put<uint8_t>(0);   // is_bigendian
  c.put<uint32_t>(3);  // step
  c.put<uint32_t>(6);  // data length
  for (int i = 0; i < 6; ++i) c.put<uint8_t>(static_cast<uint8_t>(10 * i + 1));
  EXPECT_EQ(got, c.finish());
}

#ifdef GW_HAVE_FASTCDR
/// Fast-CDR's DDS_CDR little-endian encoding of the payload (after the 4-byte header).
template <class Fill>
Bytes fastCdr(Fill fill) {
  char buf[512] = {};
  eprosima::fastcdr::FastBuffer fb(buf, sizeof buf);
  eprosima::fastcdr::Cdr cdr(fb, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  fill(cdr);
  return Bytes(buf, buf + cdr.getSerializedDataLength());
}

TEST(WireFormat, TwistStampedMatchesFastCdr) {
  auto h = toMsg(kScrew, 12.5, "gripper");
  const Bytes got = onTheWire(&geometry_msgs_msg_dds__TwistStamped__desc, "rt/robot1/cmd_vel", &h.msg);
  const Bytes ref = fastCdr([](eprosima::fastcdr::Cdr& c) {
    c << int32_t(12) << uint32_t(500000000u) << std::string("gripper");
    for (double d : {0.01, -0.02, 0.03, 0.0, 0.0, -0.25}) c << d;
  });
  ASSERT_GE(got.size(), ref.size());
  EXPECT_EQ(Bytes(got.begin(), got.begin() + 2), Bytes(ref.begin(), ref.begin() + 2));  // CDR_LE
  EXPECT_EQ(Bytes(got.begin() + 4, got.begin() + ref.size()), Bytes(ref.begin() + 4, ref.end()));
}

TEST(WireFormat, SmallImageMatchesFastCdr) {
  cv::Mat1b img(2, 3);
  for (int i = 0; i < 6; ++i) img(i / 3, i % 3) = static_cast<unsigned char>(10 * i + 1);
  auto h = toMsg(img, 1.000000001, "left_camera");
  const Bytes got = onTheWire(&sensor_msgs_msg_dds__Image__desc, "rt/left/image_raw", &h.msg);
  const Bytes ref = fastCdr([&](eprosima::fastcdr::Cdr& c) {
    c << int32_t(1) << uint32_t(1u) << std::string("left_camera") << uint32_t(2) << uint32_t(3)
      << std::string("mono8") << uint8_t(0) << uint32_t(3);
    std::vector<uint8_t> data(img.begin(), img.end());
    c << data;
  });
  ASSERT_GE(got.size(), ref.size());
  EXPECT_EQ(got.size() - ref.size(), std::size_t(got[3] & 3)) << "padding count in the options";
  EXPECT_EQ(Bytes(got.begin() + 4, got.begin() + ref.size()), Bytes(ref.begin() + 4, ref.end()));
}
#endif

}  // namespace
