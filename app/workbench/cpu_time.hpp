#pragma once
// CPU time of this process and of its GUI thread, read from /proc (Linux), for
// grasp-workbench --report-cpu.
#include <string>

namespace gw::app {

/// utime + stime, seconds, of the text of a /proc/<pid>/stat (or task stat) file:
/// fields 14 and 15 (1-based, counted after the ")" closing the command name),
/// in clock ticks of `ticks_per_s`. -1 when the text is not such a line.
double cpuSecondsFromStat(const std::string& stat_text, double ticks_per_s);
/// cpuSecondsFromStat of /proc/self/stat: the whole process (all threads).
double processCpuSeconds();
/// cpuSecondsFromStat of /proc/self/task/<pid>/stat: the main (GUI) thread only.
double mainThreadCpuSeconds();

}  // namespace gw::app
