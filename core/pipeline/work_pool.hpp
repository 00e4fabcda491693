#pragma once
// The work pool of the Monte-Carlo experiments (closed_loop_sweep, robustness_sweep,
// search_robustness): items 0..n-1 taken in order by `jobs` threads.
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace gw {

/// Runs `item(i)` for i in [0, n) on max(1, min(jobs, n)) threads; once `*cancel` is set no
/// new item starts. After each item, `progress(finished, n)` (from the worker's thread) when
/// given. Returns which items ran (1) and which were cancelled (0).
inline std::vector<char> runPool(int n, int jobs, const std::function<void(int)>& item,
                                 const std::atomic<bool>* cancel = nullptr,
                                 const std::function<void(int, int)>& progress = {}) {
  std::vector<char> done(static_cast<std::size_t>(std::max(0, n)), 0);
  std::atomic<int> next{0}, finished{0};
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      if (cancel && *cancel) return;
      item(i);
      done[static_cast<std::size_t>(i)] = 1;
      const int f = ++finished;
      if (progress) progress(f, n);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, std::min(jobs, n)); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  return done;
}

}  // namespace gw
