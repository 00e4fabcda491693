#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/parameters.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

ParameterSet sample() {
  return ParameterSet(
      {ParamSpec::real("alpha_deg", 160, 90, 180, "deg", "curvature threshold"),
       ParamSpec::integer("m", 3, 1, 20, "", "m-sampling"),
       ParamSpec::choice("method", "valley", {"valley", "otsu", "manual"}, "threshold method"),
       ParamSpec::boolean("exhaustive", false, "exhaustive refinement")});
}

TEST(Parameters, DefaultsAndTypedAccess) {
  auto p = sample();
  EXPECT_DOUBLE_EQ(p.getDouble("alpha_deg"), 160);
  EXPECT_EQ(p.getInt("m"), 3);
  EXPECT_EQ(p.getString("method"), "valley");
  EXPECT_FALSE(p.getBool("exhaustive"));
  EXPECT_TRUE(p.isDefault("m"));
}

TEST(Parameters, OutOfRangeNamesParameterAndRange) {
  auto p = sample();
  try {
    p.set("alpha_deg", 200.0);
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha_deg"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[90, 180] deg"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(p.getDouble("alpha_deg"), 160);  // unchanged
  EXPECT_THROW(p.set("method", std::string("bogus")), ParameterError);
  EXPECT_THROW(p.set("m", 2.5), ParameterError);
  EXPECT_THROW(p.set("nope", 1.0), ParameterError);
  p.set("alpha_deg", std::int64_t{170});  // int accepted for a double
  EXPECT_DOUBLE_EQ(p.getDouble("alpha_deg"), 170);
  p.reset("alpha_deg");
  EXPECT_DOUBLE_EQ(p.getDouble("alpha_deg"), 160);
}

struct TextCase {
  const char* name;
  const char* text;
  bool ok;
  const char* expect;  ///< the value as text when ok, else a part of the error message
};

void PrintTo(const TextCase& c, std::ostream* os) { *os << c.name << " (\"" << c.text << "\")"; }

class ParametersFromText : public ::testing::TestWithParam<TextCase> {};

TEST_P(ParametersFromText, ParsesOrNamesTheProblem) {
  const TextCase& c = GetParam();
  SCOPED_TRACE(std::string(c.name) + "=" + c.text);
  auto p = sample();
  const ParamValue before = p.value(c.name);
  if (c.ok) {
    p.setFromText(c.name, c.text);
    EXPECT_EQ(toString(p.value(c.name)), c.expect);
  } else {
    try {
      p.setFromText(c.name, c.text);
      FAIL() << "accepted";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
    }
    EXPECT_EQ(p.value(c.name), before);  // nothing changed
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, ParametersFromText,
    ::testing::Values(
        TextCase{"alpha_deg", "150", true, "150"}, TextCase{"alpha_deg", "150.5", true, "150.5"},
        TextCase{"alpha_deg", "1.5e2", true, "150"}, TextCase{"alpha_deg", "abc", false, "a number"},
        TextCase{"alpha_deg", "150x", false, "a number"}, TextCase{"alpha_deg", "nan", false, "finite"},
        TextCase{"alpha_deg", "200", false, "[90, 180]"}, TextCase{"m", "7", true, "7"},
        TextCase{"m", "7.5", false, "an integer"}, TextCase{"m", "", false, "an integer"},
        TextCase{"m", "99", false, "m"}, TextCase{"method", "otsu", true, "otsu"},
        TextCase{"method", "bogus", false, "method"}, TextCase{"exhaustive", "on", true, "true"},
        TextCase{"exhaustive", "0", true, "false"}, TextCase{"exhaustive", "maybe", false, "true or false"}),
    [](const ::testing::TestParamInfo<TextCase>& info) { return "case" + std::to_string(info.index); });

TEST(Parameters, FromTextUnknownNameIsAnError) {
  auto p = sample();
  EXPECT_THROW(p.setFromText("no_such", "1"), ParameterError);
}

TEST(Parameters, JsonRoundTripAndAllOrNothing) {
  auto p = sample();
  p.set("m", std::int64_t{4});
  p.set("method", std::string("otsu"));
  const std::string path = test::tempDir() + "/p.json";
  p.saveFile(path);
  auto q = sample();
  q.loadFile(path);
  EXPECT_EQ(q.getInt("m"), 4);
  EXPECT_EQ(q.getString("method"), "otsu");

  auto r = sample();
  EXPECT_THROW(r.fromJson(nlohmann::json{{"m", 5}, {"unknown_key", 1}}), ParameterError);
  EXPECT_EQ(r.getInt("m"), 3);  // nothing applied
  EXPECT_THROW(r.fromJson(nlohmann::json{{"m", 500}}), ParameterError);
}

TEST(Parameters, MalformedFileNamesTheFile) {
  const std::string path = test::tempDir() + "/bad.json";
  std::ofstream(path) << "{ \"m\": ";
  auto p = sample();
  try {
    p.loadFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(p.loadFile(path + ".missing"), InputError);
}

}  // namespace
}  // namespace gw
