// ROS 2 compatibility without ROS 2: what other DDS participants see of grasp-robot and
// of grasp-cli servo --robot dds (two other processes) on the DDS built-in publication
// topic (DCPSPublication): the topic and type names rmw_cyclonedds_cpp uses, and the
// QoS of ROS 2's profiles (commands reliable, images best-effort, volatile, no partition).
#include <gtest/gtest.h>

#include <map>

#include "child_process.hpp"
#include "dds_test_env.hpp"
#include "middleware/dds_entity.hpp"

namespace {

struct Seen {
  std::string type;
  dds_reliability_kind_t reliability = DDS_RELIABILITY_BEST_EFFORT;
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  uint32_t partitions = 0;
};

TEST(Ros2Compatibility, PublicationsCarryRos2TopicAndTypeNames) {
  gw::test::useLoopbackDomain(gw::test::domain::kRos2Names);
  const std::string dir = gw::test::tempDir(), scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  gw::test::ChildProcess robot({GW_ROBOT_PATH, scene}, dir + "/robot.txt");
  gw::test::ChildProcess cli({GW_CLI_PATH, "servo", scene, "--robot", "dds", "--frames", "20"},
                             dir + "/cli.txt");
  gw::dds::Participant p(gw::test::domain::kRos2Names);
  gw::dds::Entity reader(gw::dds::check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr), "builtin reader"));
  const std::map<std::string, std::string> expected{
      {"rt/robot1/cmd_vel", "geometry_msgs::msg::dds_::TwistStamped_"},
      {"rt/robot1/pose", "geometry_msgs::msg::dds_::PoseStamped_"},
      {"rt/robot1/status", "grasp_workbench_msgs::msg::dds_::RobotStatus_"},
      {"rt/robot1/left/image_raw", "sensor_msgs::msg::dds_::Image_"},
      {"rt/robot1/right/image_raw", "sensor_msgs::msg::dds_::Image_"}};
  std::map<std::string, Seen> seen;
  for (int i = 0; i < 500 && seen.size() < expected.size(); ++i) {  // at most ~10 s
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_take(reader.handle(), samples, infos, 16, 16);
    for (int k = 0; k < n; ++k) {
      if (!infos[k].valid_data) continue;
      const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[k]);
      if (!expected.count(e->topic_name)) continue;
      Seen s;
      s.type = e->type_name;
      dds_duration_t block = 0;
      dds_qget_reliability(e->qos, &s.reliability, &block);
      dds_qget_durability(e->qos, &s.durability);
      char** parts = nullptr;
      if (dds_qget_partition(e->qos, &s.partitions, &parts)) {
        for (uint32_t j = 0; j < s.partitions; ++j) dds_free(parts[j]);
        dds_free(parts);
      }
      seen[e->topic_name] = s;
    }
    if (n > 0) dds_return_loan(reader.handle(), samples, n);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& [topic, type] : expected) {
    SCOPED_TRACE(topic);
    ASSERT_TRUE(seen.count(topic)) << robot.output() << cli.output();
    EXPECT_EQ(seen[topic].type, type);
    const bool image = topic.find("image_raw") != std::string::npos;
    EXPECT_EQ(seen[topic].reliability, image ? DDS_RELIABILITY_BEST_EFFORT : DDS_RELIABILITY_RELIABLE);
    EXPECT_EQ(seen[topic].durability, DDS_DURABILITY_VOLATILE);
    EXPECT_EQ(seen[topic].partitions, 0u);
  }
}

}  // namespace
