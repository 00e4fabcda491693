// readJsonFile on malformed files: every problem is an InputError naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "common/file_io.hpp"

namespace gw {
namespace {

struct BadJson {
  const char* name;
  const char* text;
  const char* expected;  ///< part of the message
};

void PrintTo(const BadJson& c, std::ostream* os) { *os << c.name; }

class ReadJsonFile : public ::testing::TestWithParam<BadJson> {};

TEST_P(ReadJsonFile, MalformedFileIsAnInputErrorNamingTheFile) {
  const BadJson& c = GetParam();
  SCOPED_TRACE(c.name);
  const std::string path =
      ::testing::TempDir() + "/gw_bad_json_" + std::to_string(getpid()) + "_" + c.name + ".json";
  std::ofstream(path, std::ios::binary) << c.text;
  try {
    readJsonFile(path);
    FAIL() << "accepted: " << c.text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// "number_overflow" was found by gw_fuzz_session (tests/fuzz): nlohmann throws
// out_of_range, not parse_error, for a number beyond a double, and it escaped.
INSTANTIATE_TEST_SUITE_P(Cases, ReadJsonFile,
                         ::testing::Values(BadJson{"empty", "", "file is empty"},
                                           BadJson{"truncated", "{\"a\": [1, 2", "malformed JSON"},
                                           BadJson{"number_overflow", "{\"f_m\": 7.5e706}", "malformed JSON"},
                                           BadJson{"negative_overflow", "[-1e400]", "malformed JSON"}),
                         [](const ::testing::TestParamInfo<BadJson>& i) {
                           return std::string(i.param.name);
                         });

}  // namespace
}  // namespace gw
