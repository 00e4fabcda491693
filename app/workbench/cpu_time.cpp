#include "cpu_time.hpp"

#include <unistd.h>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace gw::app {
namespace {

double fromFile(const std::string& path) {
  std::ifstream in(path);
  const std::string s((std::istreambuf_iterator<char>(in)), {});
  return cpuSecondsFromStat(s, static_cast<double>(sysconf(_SC_CLK_TCK)));
}

}  // namespace

double cpuSecondsFromStat(const std::string& stat_text, double ticks_per_s) {
  const auto close = stat_text.rfind(')');
  if (close == std::string::npos || close + 2 > stat_text.size() || !(ticks_per_s > 0)) return -1;
  std::istringstream rest(stat_text.substr(close + 2));
  std::string tok;
  std::vector<std::string> f;
  while (rest >> tok) f.push_back(tok);
  if (f.size() < 13) return -1;
  try {
    return (std::stod(f[11]) + std::stod(f[12])) / ticks_per_s;
  } catch (const std::exception&) {
    return -1;
  }
}

double processCpuSeconds() { return fromFile("/proc/self/stat"); }

double mainThreadCpuSeconds() { return fromFile("/proc/self/task/" + std::to_string(getpid()) + "/stat"); }

}  // namespace gw::app
