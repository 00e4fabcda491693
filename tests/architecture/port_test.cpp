// Declared ports (architecture/port.hpp): a port's name and type come from one constant,
// a connection of two ports of different types does not compile, and the typed calls
// bind the same store keys as the named ones.
#include <gtest/gtest.h>

#include <string>

#include "architecture/component.hpp"

namespace gw {
namespace {

constexpr Port<int> kCount{"count"};
constexpr Port<double> kGain{"gain"};

template <class A, class B>
concept Connectable = requires(CompositeFilter& c, PortRef<A> a, PortRef<B> b) {
  c.connect(a, b);
};
template <class A, class B>
concept TaskConnectable = requires(Task& t, PortRef<A> a, PortRef<B> b) {
  t.connect(a, b);
};
template <class T, class V>
concept Writable = requires(Ports& p, Port<T> port, V v) {
  p.out(port, v);
};

static_assert(Connectable<int, int> && TaskConnectable<double, double>);
static_assert(!Connectable<int, double> && !TaskConnectable<std::string, int>,
              "ports of different types must not connect");
static_assert(Writable<int, int> && Writable<double, std::shared_ptr<const double>>);
static_assert(!Writable<int, std::string>, "a port takes only its own type");

TEST(Port, ReferencesNameTheComponentAndThePort) {
  EXPECT_EQ(at("scale", kGain).path(), "scale.gain");
  EXPECT_EQ(external(kCount).path(), "count");
  const PortSpec s = PortSpec::of(kGain, "a gain", true);
  EXPECT_EQ(s.name, "gain");
  EXPECT_EQ(s.type, std::type_index(typeid(double)));
  EXPECT_TRUE(s.optional);
}

TEST(Port, TypedAccessUsesTheBoundKeys) {
  DataStore store;
  Ports p(store, {{"count", "sensor/count"}}, {{"gain", "filter/gain"}});
  store.put<int>("sensor/count", 4);
  EXPECT_EQ(*p.requireIn(kCount), 4);
  p.out(kGain, 0.5);
  EXPECT_DOUBLE_EQ(*store.require<double>("filter/gain"), 0.5);
  p.out(kGain, std::make_shared<const double>(2.5));
  EXPECT_DOUBLE_EQ(*p.store().require<double>("filter/gain"), 2.5);
  EXPECT_THROW(p.requireIn(Port<int>{"missing"}), WiringError);
}

}  // namespace
}  // namespace gw
