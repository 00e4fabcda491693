#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "architecture/component.hpp"

namespace gw {
namespace {

struct Counter : Sensor {
  Counter() : Sensor("counter") {}
  std::vector<PortSpec> outputs() const override { return {PortSpec::of<int>("value", "a count")}; }
  void process(Ports& p) override { p.out<int>("value", ++n); }
  int n = 0;
};

struct Scale : Filter {
  explicit Scale(std::string name, double k) : Filter(std::move(name)) {
    params_.add({ParamSpec::real(this->name() + "_gain", k, -10, 10, "", "gain")});
  }
  std::vector<PortSpec> inputs() const override { return {PortSpec::of<int>("in", "")}; }
  std::vector<PortSpec> outputs() const override { return {PortSpec::of<double>("out", "")}; }
  void process(Ports& p) override {
    p.out<double>("out", *p.requireIn<int>("in") * params_.getDouble(name() + "_gain"));
  }
};

struct ToInt : Filter {
  ToInt() : Filter("to_int") {}
  std::vector<PortSpec> inputs() const override { return {PortSpec::of<double>("in", "")}; }
  std::vector<PortSpec> outputs() const override { return {PortSpec::of<int>("out", "")}; }
  void process(Ports& p) override { p.out<int>("out", static_cast<int>(*p.requireIn<double>("in"))); }
};

struct Sink : Actuator {
  Sink() : Actuator("sink") {}
  std::vector<PortSpec> inputs() const override { return {PortSpec::of<double>("in", "")}; }
  void process(Ports& p) override { last = *p.requireIn<double>("in"); }
  double last = 0;
};

TEST(Architecture, CompositeChainIsAFilterInATask) {
  auto behavior = std::make_unique<CompositeFilter>("behavior");
  behavior->addInput(PortSpec::of<int>("count", ""));
  behavior->addOutput(PortSpec::of<double>("result", ""));
  behavior->add(std::make_unique<Scale>("a", 2.0));
  behavior->add(std::make_unique<ToInt>());
  behavior->add(std::make_unique<Scale>("b", 3.0));
  behavior->connect("count", "a.in");
  behavior->connect("a.out", "to_int.in");
  behavior->connect("to_int.out", "b.in");
  behavior->connect("b.out", "result");
  EXPECT_TRUE(behavior->parameters().has("a_gain"));

  Task task;
  task.addSensor(std::make_unique<Counter>());
  task.setBehavior(std::move(behavior));
  auto& sink = static_cast<Sink&>(task.addActuator(std::make_unique<Sink>()));
  task.connect("counter.value", "behavior.count");
  task.connect("behavior.result", "sink.in");
  task.validate();
  task.step();
  EXPECT_DOUBLE_EQ(sink.last, 6.0);
  task.behavior()->parameters().set("b_gain", 0.5);
  task.step();
  EXPECT_DOUBLE_EQ(sink.last, 2.0);  // 2 * 2 = 4 -> 4 * 0.5
}

TEST(Architecture, WiringErrorsAreReported) {
  Task task;
  task.addSensor(std::make_unique<Counter>());
  task.setBehavior(std::make_unique<ToInt>());
  EXPECT_THROW(task.connect("counter.value", "to_int.in"), WiringError);  // int -> double
  EXPECT_THROW(task.connect("counter.nope", "to_int.in"), WiringError);
  EXPECT_THROW(task.validate(), WiringError);
}

TEST(Architecture, DataStoreSharesWithoutCopy) {
  DataStore store;
  cv::Mat img(480, 640, CV_8U, cv::Scalar(7));
  store.put<cv::Mat>("img", img);
  auto a = store.get<cv::Mat>("img");
  auto b = store.get<cv::Mat>("img");
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a->data, img.data);  // the pixels are shared
  EXPECT_THROW(store.get<int>("img"), WiringError);
  EXPECT_EQ(store.get<int>("absent"), nullptr);
}

}  // namespace
}  // namespace gw
