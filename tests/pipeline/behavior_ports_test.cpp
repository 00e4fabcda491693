// The behavior's ports and stage names come from the constants of pipeline/behavior_ports.hpp.
#include <gtest/gtest.h>

#include "pipeline/behavior.hpp"

namespace gw {
namespace {

TEST(BehaviorPorts, TheBehaviorDeclaresItsPortsFromTheConstants) {
  BehaviorState state;
  StageTimings timings;
  const std::unique_ptr<CompositeFilter> b = makeBehavior(state, timings);
  EXPECT_EQ(b->name(), stage::kBehavior);
  std::vector<std::string> names;
  for (const PortSpec& s : b->outputs()) names.push_back(s.name);
  const std::vector<std::string> want = {"left_perception", "right_perception", "left_grasp", "right_grasp",
                                         "left_tracking",   "search",           "search_ran", "target",
                                         "control",         "velocity"};
  EXPECT_EQ(names, want);
  EXPECT_EQ(b->outputs()[0].type, std::type_index(typeid(PerceptionResult)));
  EXPECT_EQ(b->outputs()[9].type, std::type_index(typeid(VelocityScrew)));
  std::vector<std::string> children;
  for (const auto& c : b->children()) children.push_back(c->name());
  EXPECT_EQ(children, (std::vector<std::string>{"perception", "tracking", "external", "target", "control"}));
}

TEST(BehaviorPorts, StageReferencesNameTheStageAndThePort) {
  EXPECT_EQ(at(stage::kPerception, ports::kLeftPerception).path(), "perception.left_perception");
  EXPECT_EQ(at(stage::kRobotActuatorName, ports::kVelocityPort).path(), "robot.velocity");
}

}  // namespace
}  // namespace gw
