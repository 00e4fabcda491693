// grasp-cli's command line (CLI11): help per command and per option, parameter
// options generated from the parameter specs, command-line order of parameter
// options, exit status 2 and a one-line message for bad options.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "pipeline/engine.hpp"
#include "support/program_run.hpp"
#include "support/test_support.hpp"

namespace {

using CliRun = gw::test::ProgramRun;
using gw::test::slurp;

CliRun cli(const std::string& args) { return gw::test::runProgram(GW_CLI_PATH, args); }

std::string rectImage() {
  const std::string path = gw::test::tempDir() + "/rect.png";
  cv::imwrite(path,
              gw::test::drawPolygon({320, 240}, gw::test::rotatedRect({160, 120}, 150, 60, 25), 220, 30));
  return path;
}

TEST(CliOptions, HelpListsEveryCommand) {
  const CliRun r = cli("--help");
  EXPECT_EQ(r.code, 0) << r.err;
  for (const char* c : {"search", "track", "render", "landmark", "servo"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  EXPECT_EQ(cli("").code, 2);
  const CliRun unknown = cli("frobnicate");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos) << unknown.err;
}

TEST(CliOptions, EveryParameterIsAnOptionWithItsRangeInTheHelp) {
  gw::ParameterSet search(gw::PerceptionParams::specs());
  search.add(gw::GraspParams::specs());
  const CliRun r = cli("search --help");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& s : search.specs()) {
    SCOPED_TRACE(s.name);
    const auto at = r.out.find("--" + s.name + " ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NE(r.out.find(s.rangeText(), at), std::string::npos);
  }
  for (const char* o : {"--json", "--overlay", "--repeat", "--alpha", "--params", "--help-params"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
  gw::Engine engine;  // servo: every engine parameter
  const CliRun servo = cli("servo --help");
  ASSERT_EQ(servo.code, 0) << servo.err;
  for (const auto& s : engine.parameters().specs())
    EXPECT_NE(servo.out.find("--" + s.name), std::string::npos) << s.name;
}

TEST(CliOptions, ParameterOptionsApplyInCommandLineOrder) {
  const std::string img = rectImage(), json = gw::test::tempDir() + "/p.json";
  auto alphaOf = [&](const std::string& opts) {
    const CliRun r = cli("search " + img + " --json " + json + " " + opts);
    EXPECT_EQ(r.code, 0) << opts << ": " << r.err;
    return nlohmann::json::parse(slurp(json))["parameters"]["alpha_deg"].get<double>();
  };
  EXPECT_EQ(alphaOf("--alpha 150 --param alpha_deg=140"), 140.0);
  EXPECT_EQ(alphaOf("--param alpha_deg=140 --alpha 150"), 150.0);
  EXPECT_EQ(alphaOf("--alpha_deg=155"), 155.0);
  EXPECT_EQ(alphaOf("--alpha_deg 165 --beta_deg 12"), 165.0);
}

TEST(CliOptions, BadValuesNameTheOptionOrParameterAndExitWith2) {
  const std::string img = rectImage(), scene = gw::test::sourceDir() + "/samples/scenes/default.json";
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       std::vector<Case>{{"search " + img + " --alpha_deg 500", "alpha_deg"},
                         {"search " + img + " --repeat x", "expects an integer, got 'x'"},
                         {"search " + img + " --param alpha_deg", "--param expects name=value"},
                         {"search " + img + " --bogus 1", "--bogus"},
                         {"search", "missing IMAGE"},
                         {"servo " + scene + " --lambda fast", "expects a number"},
                         {"servo " + scene + " --start 1,2,3", "--start expects x_m,y_m,z_m,yaw_deg"},
                         {"render builtin --frames 0 --out /tmp/x", "--frames must be in"}}) {
    SCOPED_TRACE(c.args);
    const CliRun r = cli(c.args);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(CliOptions, HelpParamsListsTheParameters) {
  const CliRun r = cli("track --help-params");
  ASSERT_EQ(r.code, 0) << r.err;
  gw::ParameterSet set(gw::TrackingParams::specs());
  for (const auto& s : set.specs())
    EXPECT_NE(r.out.find("--param " + s.name + "="), std::string::npos) << s.name;
}

}  // namespace
