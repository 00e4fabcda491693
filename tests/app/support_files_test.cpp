// Small workbench helpers without a window: recent files, session-file sniffing,
// /proc CPU-time parsing.
#include <gtest/gtest.h>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include "cpu_time.hpp"
#include "recent_files.hpp"
#include "session_file.hpp"

using namespace gw::app;

TEST(RecentFiles, NewestFirstEachOnceAtMostMax) {
  RecentFiles recent(3);
  recent.clear();
  QTemporaryDir dir;
  const QString a = dir.filePath("a.png"), b = dir.filePath("b.png"), c = dir.filePath("c.png");
  recent.add(a);
  recent.add(b);
  recent.add("camera:1");
  recent.add(c);  // a falls off
  EXPECT_EQ(recent.list(), (QStringList{c, "camera:1", b}));
  recent.add(b);  // moves to the front, not duplicated
  EXPECT_EQ(recent.list(), (QStringList{b, c, "camera:1"}));
  QDir::setCurrent(dir.path());
  recent.add("a.png");  // relative: stored absolute
  EXPECT_EQ(recent.list().front(), QFileInfo(a).absoluteFilePath());
  recent.clear();
  EXPECT_TRUE(recent.list().isEmpty());
}

TEST(SessionFileSniffing, SessionsByExtensionOrFormatKey) {
  QTemporaryDir dir;
  auto write = [&](const QString& name, const QByteArray& text) {
    QFile f(dir.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return dir.filePath(name);
  };
  EXPECT_TRUE(isSessionFile(write("x.gwsession", "{}")));
  EXPECT_TRUE(isSessionFile(write("s.json", R"({"format": "grasp-workbench-session", "version": 1})")));
  EXPECT_FALSE(isSessionFile(write("scene.json", R"({"objects": []})")));
  EXPECT_FALSE(isSessionFile(write("img.png", "grasp-workbench-session")));
  EXPECT_FALSE(isSessionFile(dir.filePath("missing.json")));
}

TEST(CpuTime, ParsesUtimeAndStimeAfterTheCommandName) {
  // Fields 14 (utime) and 15 (stime) are 250 and 50 ticks; the name holds ") ".
  const std::string stat = "1234 (my) prog) R 1 1 1 0 -1 4194560 0 0 0 0 250 50 0 0 20 0 3";
  EXPECT_DOUBLE_EQ(cpuSecondsFromStat(stat, 100), 3.0);
  EXPECT_DOUBLE_EQ(cpuSecondsFromStat("1 (x) R 1 2", 100), -1);
  EXPECT_DOUBLE_EQ(cpuSecondsFromStat("no parenthesis", 100), -1);
  EXPECT_DOUBLE_EQ(cpuSecondsFromStat(stat, 0), -1);
  EXPECT_GE(processCpuSeconds(), 0.0);
  EXPECT_GE(mainThreadCpuSeconds(), 0.0);
}
