// BackgroundJob (app/workbench/background_job.hpp), the skeleton of the Benchmark and
// Experiments runners: started / progress / finished in order on the GUI thread, a
// second start while one runs and an invalid input refused with failed(), cancel seen
// by the job, and an error stored with its result.
#include <gtest/gtest.h>
#include <QCoreApplication>
#include <QSignalSpy>
#include <thread>

#include "background_job.hpp"

namespace {

class CountingJob : public gw::app::BackgroundJob {
 public:
  CountingJob() : BackgroundJob(QStringLiteral("a count"), nullptr) {}
  ~CountingJob() override { stop(); }  // the job reads `gate`
  /// Counts to `total` (polling cancel between steps, each waiting for `gate` to open).
  bool start(int total, const std::string& invalid = {}, QString error = {}) {
    if (!begin(invalid)) return false;
    launch(total, [this, total, error] {
      int done = 0;
      for (; done < total && !cancelRequested(); ++done) {
        while (!gate.load() && !cancelRequested()) std::this_thread::yield();
        progressReporter()(done + 1, total);
      }
      deliver([this, done, error] {
        counted = done;
        return error;
      });
    });
    return true;
  }
  std::atomic<bool> gate{true};
  int counted = -1;
};

bool waitDone(CountingJob& j) {
  QSignalSpy done(&j, &gw::app::BackgroundJob::finished);
  for (int i = 0; i < 100 && j.running(); ++i) done.wait(100);
  return !j.running();
}

}  // namespace

TEST(BackgroundJob, ReportsStartProgressAndResultOnTheGuiThread) {
  CountingJob j;
  QSignalSpy started(&j, &gw::app::BackgroundJob::started), progress(&j, &gw::app::BackgroundJob::progress),
      failed(&j, &gw::app::BackgroundJob::failed);
  ASSERT_TRUE(j.start(5));
  EXPECT_TRUE(j.running());
  ASSERT_TRUE(waitDone(j));
  QCoreApplication::processEvents();
  ASSERT_EQ(started.count(), 1);
  EXPECT_EQ(started.at(0).at(0).toInt(), 5);
  ASSERT_EQ(progress.count(), 5);
  EXPECT_EQ(progress.last().at(0).toInt(), 5);
  EXPECT_EQ(j.counted, 5);
  EXPECT_EQ(failed.count(), 0);
}

TEST(BackgroundJob, RefusesASecondStartAndAnInvalidInput) {
  CountingJob j;
  QSignalSpy failed(&j, &gw::app::BackgroundJob::failed);
  j.gate = false;
  ASSERT_TRUE(j.start(3));
  EXPECT_FALSE(j.start(3));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_EQ(failed.at(0).at(0).toString(), "a count is already running");
  j.gate = true;
  ASSERT_TRUE(waitDone(j));
  EXPECT_FALSE(j.start(3, "count: runs must be >= 1"));
  EXPECT_EQ(failed.last().at(0).toString(), "count: runs must be >= 1");
  EXPECT_FALSE(j.running());
}

TEST(BackgroundJob, CancelStopsTheJobAndItsPartialResultIsDelivered) {
  CountingJob j;
  j.gate = false;
  ASSERT_TRUE(j.start(1000));
  j.cancel();
  ASSERT_TRUE(waitDone(j));
  EXPECT_GE(j.counted, 0);
  EXPECT_LT(j.counted, 1000);
}

TEST(BackgroundJob, AnErrorIsReportedAndTheResultStillStored) {
  CountingJob j;
  QSignalSpy failed(&j, &gw::app::BackgroundJob::failed), finished(&j, &gw::app::BackgroundJob::finished);
  ASSERT_TRUE(j.start(2, {}, QStringLiteral("scene.json: not found")));
  ASSERT_TRUE(waitDone(j));
  ASSERT_EQ(failed.count(), 1);
  EXPECT_EQ(failed.at(0).at(0).toString(), "scene.json: not found");
  EXPECT_EQ(finished.count(), 1);
  EXPECT_EQ(j.counted, 2);
}

TEST(BackgroundJob, DestroyingARunningJobCancelsAndJoins) {
  auto j = std::make_unique<CountingJob>();
  j->gate = false;
  ASSERT_TRUE(j->start(1000000));
  j.reset();                          // must return: the destructor cancels the job and joins its thread
  QCoreApplication::processEvents();  // its queued delivery is dropped with the object
  SUCCEED();
}
