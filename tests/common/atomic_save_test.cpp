// Saves survive SIGKILL: a child process saves a file over and over through the
// product's save functions (writeFileAtomic, which the workbench's session save
// also calls; ParameterSet::saveFile; saveCalibration) and the parent kills it
// at seeded random moments. After every kill the file on disk must be one
// complete version (old or new), never empty, truncated or mixed. Half the
// kills wait until the child is inside a save; a stray temporary file left
// beside the file shows a kill landed mid-write, and the test asserts that
// happened, so it really exercised the dangerous window.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <thread>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "common/file_io.hpp"
#include "common/parameters.hpp"

namespace gw {
namespace {

namespace fs = std::filesystem;

// Version k of a large file: every line names k, so a mix of versions is detected.
std::string bigContent(int k) {
  std::string line =
      "version " + std::to_string(k) + " " + std::string(90, static_cast<char>('a' + k % 26)) + "\n";
  std::string s;
  s.reserve(line.size() * 40000);
  for (int i = 0; i < 40000; ++i) s += line;  // ~4 MB
  return s + "end " + std::to_string(k) + "\n";
}

ParameterSet bigParameters(int k) {
  ParameterSet p({ParamSpec::real("gain", 1.0, 0.0, 1e9, "", "version"),
                  ParamSpec::text("payload", "", "a large value")});
  p.set("gain", static_cast<double>(k));
  p.set("payload", std::string(2'000'000, static_cast<char>('a' + k % 26)));
  return p;
}

StereoCalibration calibrationVersion(int k) {
  StereoCalibration c;
  c.baseline_m = 0.1 + 0.001 * k;
  return c;
}

// Temporary files beside `path` (a writer is between creating and renaming one,
// or was killed there); removes them when `remove`.
int temporaries(const fs::path& path, bool remove) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(path.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name.rfind(path.filename().string() + ".tmp", 0) == 0) {
      if (remove) fs::remove(e.path());
      ++n;
    }
  }
  return n;
}

// Waits (at most 30 s) until the writer has a temporary file open, i.e. is inside a save.
void waitUntilWriting(const fs::path& path) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (temporaries(path, false) == 0 && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::microseconds(20));
}

// Saves version 0, then `kills` times: forks a child that saves versions 1, 2, ...
// without end, SIGKILLs it and lets `check` read the file. Even kills come after a
// seeded random delay (anywhere in the save loop); odd kills once the child is
// inside a save (its temporary file exists) plus a random 0-3 ms, so that the
// dangerous window is hit whatever the machine's speed. Returns how many kills
// landed mid-write (a temporary file was left behind).
int killDuringSaves(const fs::path& path, int kills, const std::function<void(int)>& save,
                    const std::function<void()>& check) {
  save(0);
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> delay_us(0, 60000);
  int mid_write = 0;
  for (int i = 0; i < kills; ++i) {
    const pid_t pid = fork();
    if (pid == 0) {
      for (int k = 1;; ++k) save(k);
    }
    EXPECT_GT(pid, 0);
    if (pid <= 0) return mid_write;
    if (i % 2 == 1) waitUntilWriting(path);
    std::this_thread::sleep_for(std::chrono::microseconds(i % 2 == 1 ? delay_us(rng) / 20 : delay_us(rng)));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the writer ended on its own";
    SCOPED_TRACE("kill " + std::to_string(i));
    check();
    mid_write += temporaries(path, true) > 0;
  }
  return mid_write;
}

class AtomicSave : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("gw_atomic_save_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicSave, KilledWriterLeavesACompleteLargeFile) {
  const fs::path path = dir_ / "session.json";
  const int mid = killDuringSaves(
      path, 30, [&](int k) { writeFileAtomic(path.string(), bigContent(k)); },
      [&] {
        const std::string text = readTextFile(path.string());
        ASSERT_GT(text.size(), 8u);
        const int k = std::stoi(text.substr(8, text.find(' ', 8) - 8));
        ASSERT_EQ(text, bigContent(k)) << "the file is not one complete version";
      });
  EXPECT_GE(mid, 1) << "no kill landed during a write: the test did not exercise the window";
}

TEST_F(AtomicSave, KilledParameterSaveLeavesALoadableFile) {
  const fs::path path = dir_ / "params.json";
  // Built before the fork, so the child spends its time saving (versions 0 and 1 alternate).
  const ParameterSet versions[2] = {bigParameters(0), bigParameters(1)};
  const int mid = killDuringSaves(
      path, 20, [&](int k) { versions[k % 2].saveFile(path.string()); },
      [&] {
        ParameterSet p = bigParameters(0);
        ASSERT_NO_THROW(p.loadFile(path.string()));
        const int k = static_cast<int>(p.getDouble("gain"));
        EXPECT_EQ(p.getString("payload"), bigParameters(k).getString("payload"));
      });
  EXPECT_GE(mid, 1) << "no kill landed during a write";
}

TEST_F(AtomicSave, KilledCalibrationSaveLeavesALoadableFile) {
  for (const char* ext : {".json", ".yml"}) {
    SCOPED_TRACE(ext);
    const fs::path path = dir_ / (std::string("head") + ext);
    killDuringSaves(
        path, 15, [&](int k) { saveCalibration(calibrationVersion(k), path.string()); },
        [&] {
          StereoCalibration c;
          ASSERT_NO_THROW(c = loadCalibration(path.string()));
          const double k = (c.baseline_m - 0.1) / 0.001;
          EXPECT_NEAR(k, std::round(k), 1e-6) << "baseline " << c.baseline_m << " is no saved version";
        });
  }
}

TEST(AtomicSaveErrors, MissingFolderNamesTheFileAndLeavesNothing) {
  const std::string path = ::testing::TempDir() + "/gw_no_such_folder/x.json";
  try {
    writeFileAtomic(path, "{}");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(AtomicSaveErrors, ReplacedFileKeepsItsPermissions) {
  const fs::path path = fs::path(::testing::TempDir()) / ("gw_perm_" + std::to_string(getpid()));
  writeFileAtomic(path.string(), "old");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomic(path.string(), "new");
  EXPECT_EQ(readTextFile(path.string()), "new");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  fs::remove(path);
}

}  // namespace
}  // namespace gw
