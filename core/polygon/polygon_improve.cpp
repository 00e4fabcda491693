#include "polygon/polygon_improve.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>

namespace gw {
namespace {

/// Removes vertices, cheapest E2 increase first, until `budget` remain.
std::vector<int> removeCheapest(const ChordCost& c, const std::vector<int>& v, int budget) {
  const int m = static_cast<int>(v.size());
  std::vector<int> prev(m), next(m), stamp(m, 0);
  std::vector<char> alive(m, 1);
  for (int i = 0; i < m; ++i) prev[i] = (i + m - 1) % m, next[i] = (i + 1) % m;
  auto removal = [&](int i) {
    const int a = v[prev[i]], b = v[i], d = v[next[i]];
    return c.e2(a, d) - c.e2(a, b) - c.e2(b, d);
  };
  using Entry = std::tuple<double, int, int>;  // cost, vertex, stamp (ties: lower vertex first)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
  for (int i = 0; i < m; ++i) q.emplace(removal(i), i, 0);
  int count = m;
  while (count > budget && !q.empty()) {
    const auto [cost, i, s] = q.top();
    q.pop();
    if (!alive[i] || s != stamp[i]) continue;
    alive[i] = 0;
    --count;
    const int p = prev[i], n = next[i];
    next[p] = n, prev[n] = p;
    for (int k : {p, n}) q.emplace(removal(k), k, ++stamp[k]);
  }
  std::vector<int> out;
  for (int i = 0; i < m; ++i)
    if (alive[i]) out.push_back(v[i]);
  return out;
}

/// Index strictly between a and b (cyclic, forward) minimising the two chords' E2; -1 if none.
int bestSplit(const ChordCost& c, int a, int b, double* value = nullptr) {
  const int n = c.size();
  int arg = -1;
  double best = 0;
  for (int p = (a + 1) % n; p != b; p = (p + 1) % n) {
    const double e = c.e2(a, p) + c.e2(p, b);
    if (arg < 0 || e < best) best = e, arg = p;
  }
  if (value) *value = best;
  return arg;
}

}  // namespace

std::vector<int> repairVertexBudget(const ChordCost& cost, std::vector<int> v, int budget) {
  const int n = cost.size();
  budget = std::min(std::max(budget, 3), n);
  if (v.size() < 2) v = {0, n / 2};
  if (static_cast<int>(v.size()) > budget) v = removeCheapest(cost, v, budget);
  while (static_cast<int>(v.size()) < budget) {
    const std::size_t m = v.size();
    std::size_t worst = m;
    double worst_e2 = -1;
    for (std::size_t j = 0; j < m; ++j) {
      const int a = v[j], b = v[(j + 1) % m];
      if ((b - a + n) % n == 1) continue;  // no point between
      const double e = cost.e2(a, b);
      if (e > worst_e2) worst_e2 = e, worst = j;
    }
    if (worst == m) break;
    v.push_back(bestSplit(cost, v[worst], v[(worst + 1) % m]));
    std::sort(v.begin(), v.end());
  }
  return v;
}

int shiftVertices(const ChordCost& cost, std::vector<int>& v, int max_passes) {
  const std::size_t m = v.size();
  if (m < 3) return 0;
  int passes = 0;
  for (bool moved = true; moved && passes < max_passes; ++passes) {
    moved = false;
    for (std::size_t j = 0; j < m; ++j) {
      const int a = v[(j + m - 1) % m], b = v[(j + 1) % m];
      const double now = cost.e2(a, v[j]) + cost.e2(v[j], b);
      double best = 0;
      const int p = bestSplit(cost, a, b, &best);
      if (p >= 0 && p != v[j] && best < now - 1e-9 * (1 + now)) v[j] = p, moved = true;
    }
  }
  std::sort(v.begin(), v.end());
  return passes;
}

}  // namespace gw
