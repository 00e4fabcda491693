#pragma once
// The workbench as the GUI tests drive it: a Session, its MainWindow and the
// errors it logged, with helpers that wait for the engine's worker thread.
#include <gtest/gtest.h>
#include <QStringList>

#include "main_window.hpp"
#include "session.hpp"
#include "status_bar.hpp"
#include "support/test_support.hpp"
#include "workbench_actions.hpp"

namespace gw::test {

inline QString sceneDefault() { return QString::fromStdString(sourceDir() + "/samples/scenes/default.json"); }

struct Workbench {
  app::Session session;
  app::MainWindow window{&session};
  QStringList errors;  ///< every message logged at error level
  Workbench() {
    QObject::connect(&session, &app::Session::logMessage, [this](gw::LogLevel l, const QString& m) {
      if (l == gw::LogLevel::Error) errors << m;
    });
    session.playback()->setHistoryBudget(256u << 20, 100);
  }
  /// Opens a path as the user would (File > Open, drag and drop) and waits for the first frame.
  void open(const QString& p) {
    window.actions()->openPath(p);
    ASSERT_TRUE(session.engine()->waitIdle(30000));
  }
  /// Steps forward n frames, waiting for each.
  void steps(int n) {
    for (int i = 0; i < n; ++i) {
      session.playback()->stepForward();
      ASSERT_TRUE(session.engine()->waitIdle());
    }
  }
  int frameIndex() const {
    return session.playback()->currentFrame() ? session.playback()->currentFrame()->frame_index : -1;
  }
};

}  // namespace gw::test
