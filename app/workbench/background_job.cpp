#include "background_job.hpp"

#include <QMetaObject>

namespace gw::app {

BackgroundJob::BackgroundJob(QString what, QObject* parent) : QObject(parent), what_(std::move(what)) {}

BackgroundJob::~BackgroundJob() { stop(); }

void BackgroundJob::stop() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool BackgroundJob::begin(const std::string& invalid) {
  if (running_) {
    emit failed(tr("%1 is already running").arg(what_));
    return false;
  }
  if (!invalid.empty()) {
    emit failed(QString::fromStdString(invalid));
    return false;
  }
  if (thread_.joinable()) thread_.join();
  cancel_ = false;
  running_ = true;
  return true;
}

void BackgroundJob::launch(int total, std::function<void()> work) {
  emit started(total);
  thread_ = std::thread(std::move(work));
}

void BackgroundJob::deliver(std::function<QString()> store) {
  QMetaObject::invokeMethod(
      this,
      [this, store = std::move(store)] {
        running_ = false;
        const QString error = store();
        if (!error.isEmpty()) emit failed(error);
        emit finished();
      },
      Qt::QueuedConnection);
}

std::function<void(int, int)> BackgroundJob::progressReporter() {
  return [this](int done, int total) {
    QMetaObject::invokeMethod(
        this, [this, done, total] { emit progress(done, total); }, Qt::QueuedConnection);
  };
}

}  // namespace gw::app
