#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "common/param_table.hpp"

namespace gw {
namespace {

enum class Colour { Red, Green, Blue };
inline constexpr auto kColourTable =
    makeEnumTable<Colour>("colour", {{Colour::Red, "red"}, {Colour::Green, "green"}, {Colour::Blue, "blue"}});
constexpr const auto& enumTable(Colour) { return kColourTable; }

struct Inner {
  int count = 3;
};

struct Sample {
  double angle_rad = 0.5;
  Inner inner;
  bool on = true;
  Colour colour = Colour::Green;
  double limit = 5.0;

  static const ParamTable<Sample>& table() {
    using F = ParamFields<Sample>;
    static const ParamTable<Sample> t(
        "sample",
        {F::real("angle_deg", &Sample::angle_rad, 0, 360, "deg", "an angle kept in rad", 180 / CV_PI),
         F::integer(
             "count", [](auto& s) -> auto& { return s.inner.count; }, 1, 10, "", "nested member"),
         F::boolean("on", &Sample::on, "a flag"),
         F::choice("colour", &Sample::colour, kColourTable, "a colour"),
         F::real("limit", &Sample::limit, 0, 10, "m", "a limit")},
        [](const Sample& s) {
          if (s.limit < s.inner.count) throw ParameterError("limit below count");
        });
    return t;
  }
  static Sample fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
};

TEST(EnumTable, NamesParsesAndListsChoices) {
  EXPECT_STREQ(enumName(Colour::Blue), "blue");
  EXPECT_EQ(parseEnum<Colour>("green"), Colour::Green);
  EXPECT_EQ(enumChoices<Colour>(), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(kColourTable.choicesText(), "{red, green, blue}");
  try {
    parseEnum<Colour>("pink");
    FAIL() << "no error for an unknown name";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "colour = 'pink' is not one of {red, green, blue}");
  }
  static_assert(kColourTable.name(Colour::Red)[0] == 'r', "names are usable at compile time");
}

TEST(ParamTable, SpecsTakeDefaultsFromTheStruct) {
  const auto specs = Sample::table().specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].name, "angle_deg");
  EXPECT_EQ(specs[0].group, "sample");
  EXPECT_EQ(specs[0].unit, "deg");
  EXPECT_NEAR(std::get<double>(specs[0].default_value), 0.5 * 180 / CV_PI, 1e-12);
  EXPECT_EQ(std::get<std::int64_t>(specs[1].default_value), 3);
  EXPECT_EQ(specs[1].type, ParamType::Int);
  EXPECT_EQ(std::get<bool>(specs[2].default_value), true);
  EXPECT_EQ(specs[3].type, ParamType::Choice);
  EXPECT_EQ(std::get<std::string>(specs[3].default_value), "green");
  EXPECT_EQ(specs[3].choices, enumChoices<Colour>());
}

TEST(ParamTable, FromParametersReadsEveryFieldAndKeepsDefaultsOfAbsentNames) {
  ParameterSet p(Sample::table().specs());
  p.set("angle_deg", 90.0);
  p.set("count", std::int64_t{7});
  p.set("on", false);
  p.set("colour", std::string("blue"));
  p.set("limit", 8.0);
  const Sample s = Sample::fromParameters(p);
  EXPECT_NEAR(s.angle_rad, CV_PI / 2, 1e-12);
  EXPECT_EQ(s.inner.count, 7);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.colour, Colour::Blue);
  EXPECT_DOUBLE_EQ(s.limit, 8.0);

  const ParameterSet partial({ParamSpec::integer("count", 1, 1, 10, "", "")});
  const Sample d = Sample::fromParameters(partial);
  EXPECT_EQ(d.inner.count, 1);
  EXPECT_DOUBLE_EQ(d.angle_rad, 0.5);
  EXPECT_EQ(d.colour, Colour::Green);
}

TEST(ParamTable, ToParametersRoundTripsAndTheCheckRejects) {
  Sample s;
  s.angle_rad = 1.0;
  s.inner.count = 9;
  s.colour = Colour::Red;
  s.limit = 9.5;
  ParameterSet p(Sample::table().specs());
  Sample::table().toParameters(s, p);
  EXPECT_EQ(p.getString("colour"), "red");
  const Sample back = Sample::fromParameters(p);
  EXPECT_NEAR(back.angle_rad, 1.0, 1e-12);
  EXPECT_EQ(back.inner.count, 9);
  EXPECT_EQ(back.colour, Colour::Red);
  p.set("limit", 1.0);
  EXPECT_THROW(Sample::fromParameters(p), ParameterError);
}

TEST(ParamCache, RebuildsOnlyWhenTheSetChanged) {
  ParameterSet p(Sample::table().specs());
  ParamCache<Sample> cache;
  const std::uint64_t r0 = p.revision();
  EXPECT_EQ(cache.get(p).inner.count, 3);
  p.set("count", std::int64_t{3});  // same value: no new revision
  EXPECT_EQ(p.revision(), r0);
  p.set("count", std::int64_t{4});
  EXPECT_NE(p.revision(), r0);
  EXPECT_EQ(cache.get(p).inner.count, 4);
  ParameterSet other(Sample::table().specs());  // another set never shares a revision
  EXPECT_NE(other.revision(), p.revision());
  EXPECT_EQ(cache.get(other).inner.count, 3);
}

}  // namespace
}  // namespace gw
