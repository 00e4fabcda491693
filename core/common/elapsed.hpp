#pragma once
// Wall time elapsed since a steady-clock instant, for the timings results report.
#include <chrono>

namespace gw {

/// Milliseconds of std::chrono::steady_clock from t0 to now.
inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace gw
