#include "polygon/genetic.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

#include "common/error.hpp"

namespace gw {

const char* name(GaStopCriterion c) { return enumName(c); }

GaStopCriterion gaStopCriterionFromName(const std::string& s) { return kGaStopCriterionTable.parse(s); }

namespace {

struct Individual {
  BitString bits;
  double value = 0;
};

void evaluateAll(std::vector<Individual>& v, const GaEvaluate& evaluate, const GaImprove& improve,
                 int threads) {
  auto work = [&](std::size_t from, std::size_t step) {
    for (std::size_t i = from; i < v.size(); i += step)
      v[i].value = improve ? improve(v[i].bits) : evaluate(v[i].bits);
  };
  if (threads < 2 || v.size() < 2) {
    work(0, 1);
    return;
  }
  std::thread other(work, 1, 2);
  work(0, 2);
  other.join();
}

class Breeder {
 public:
  Breeder(const GaParams& p, std::size_t length)
      : p_(p),
        rng_(p.seed),
        mutation_(p.mutation_prob < 0 ? 1.0 / static_cast<double>(length) : p.mutation_prob) {}

  const Individual& tournament(const std::vector<Individual>& pop) {
    std::uniform_int_distribution<std::size_t> pick(0, pop.size() - 1);
    const Individual& a = pop[pick(rng_)];
    const Individual& b = pop[pick(rng_)];
    return b.value < a.value ? b : a;
  }

  BitString child(const std::vector<Individual>& pop) {
    BitString c = tournament(pop).bits;
    const BitString& other = tournament(pop).bits;
    std::uniform_real_distribution<double> u(0, 1);
    if (u(rng_) < p_.crossover_prob && c.size() > 1) {  // two-point crossover
      std::uniform_int_distribution<std::size_t> cut(0, c.size());
      std::size_t a = cut(rng_), b = cut(rng_);
      if (a > b) std::swap(a, b);
      std::copy(other.begin() + static_cast<std::ptrdiff_t>(a),
                other.begin() + static_cast<std::ptrdiff_t>(b), c.begin() + static_cast<std::ptrdiff_t>(a));
    }
    mutate(c);
    return c;
  }

  void mutate(BitString& c) {
    std::uniform_real_distribution<double> u(0, 1);
    for (auto& bit : c)
      if (u(rng_) < mutation_) bit ^= 1;
  }

 private:
  const GaParams& p_;
  std::mt19937_64 rng_;
  double mutation_;
};

GaGeneration summary(const std::vector<Individual>& pop) {
  GaGeneration g{pop.front().value, 0};
  for (const auto& x : pop) {
    g.best = std::min(g.best, x.value);
    g.mean += x.value;
  }
  g.mean /= static_cast<double>(pop.size());
  return g;
}

double largestEqualShare(const std::vector<Individual>& pop) {
  std::vector<double> v;
  v.reserve(pop.size());
  for (const auto& x : pop) v.push_back(x.value);
  std::sort(v.begin(), v.end());
  std::size_t best = 1, run = 1;
  for (std::size_t i = 1; i < v.size(); ++i) {
    run = v[i] == v[i - 1] ? run + 1 : 1;
    best = std::max(best, run);
  }
  return static_cast<double>(best) / static_cast<double>(v.size());
}

}  // namespace

GaResult runGenetic(std::vector<BitString> initial, const GaEvaluate& evaluate, const GaParams& params,
                    const GaThreshold& threshold, const GaProgress& progress, const GaImprove& improve) {
  if (initial.empty() || initial.front().empty()) throw std::invalid_argument("GA: empty initial population");
  std::vector<Individual> pop;
  for (auto& b : initial) pop.push_back({std::move(b), 0});
  evaluateAll(pop, evaluate, improve, params.threads);
  Breeder breeder(params, pop.front().bits.size());
  std::multiset<BitString> members;
  for (const auto& x : pop) members.insert(x.bits);
  const auto by_value = [](const Individual& a, const Individual& b) { return a.value < b.value; };
  std::stable_sort(pop.begin(), pop.end(), by_value);

  GaResult r;
  r.history.push_back(summary(pop));
  const std::size_t n_children = std::clamp<std::size_t>(
      static_cast<std::size_t>(params.replace_fraction * pop.size() + 0.5), 1, pop.size());
  int unchanged = 0;
  r.stop_reason = "generations";
  for (int g = 1; g <= params.max_generations; ++g) {
    std::vector<Individual> kids(n_children);
    for (auto& k : kids) {
      k.bits = breeder.child(pop);
      for (int tries = 0; params.no_duplicates && tries < 10 && members.count(k.bits); ++tries)
        breeder.mutate(k.bits);
    }
    evaluateAll(kids, evaluate, improve, params.threads);
    std::size_t replaced = 0;
    for (std::size_t i = 0; i < n_children; ++i) {  // children replace the worst
      if (improve && params.no_duplicates && members.count(kids[i].bits)) continue;
      Individual& worst = pop[pop.size() - 1 - replaced++];
      members.erase(members.find(worst.bits));
      worst = std::move(kids[i]);
      members.insert(worst.bits);
    }
    const double before = pop.front().value;
    std::stable_sort(pop.begin(), pop.end(), by_value);
    r.generations = g;
    r.history.push_back(summary(pop));
    unchanged = pop.front().value < before ? 0 : unchanged + 1;
    r.best = pop.front().bits;
    r.best_value = pop.front().value;
    if (progress && !progress(r)) {
      r.stop_reason = "cancelled";
      break;
    }
    if (params.stop == GaStopCriterion::Stability && unchanged >= params.stability_generations) {
      r.stop_reason = "stability";
      break;
    }
    if (params.stop == GaStopCriterion::TooSimilar && largestEqualShare(pop) >= params.similarity_fraction) {
      r.stop_reason = "similar";
      break;
    }
    if (params.stop == GaStopCriterion::Threshold && threshold &&
        threshold(pop.front().bits, pop.front().value)) {
      r.stop_reason = "threshold";
      break;
    }
  }
  r.best = pop.front().bits;
  r.best_value = pop.front().value;
  return r;
}

}  // namespace gw
