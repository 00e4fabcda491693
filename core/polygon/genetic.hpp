#pragma once
// A small generic genetic algorithm over bit strings (the GA of thesis 4.3.2,
// configured as PGAPack's defaults [108], which the thesis used):
//  - steady state: each generation creates `replace_fraction` * population
//    children that replace the worst individuals (PGAPack: 10 %, "best" policy);
//  - binary tournament selection of the two parents;
//  - two-point crossover with probability crossover_prob (0.85), else a copy;
//  - bit-flip mutation with probability mutation_prob per bit (default 1/L);
//  - with no_duplicates, a child equal to an individual already in the
//    population is mutated again (up to 10 times; PGAPack's NoDuplicates flag,
//    off by default as in PGAPack).
// Minimisation: lower evaluation = better. Stops after max_generations, or
// earlier by the selected criterion (thesis 4.3.2): Stability = the best
// evaluation unchanged for stability_generations (PGAPack MaxNoChange = 100),
// TooSimilar = at least similarity_fraction of the population shares one
// evaluation value (PGAPack MaxSimilarity = 95 %), Threshold = the caller's
// predicate holds for the best individual.
//
// Optional local improvement (a memetic step, not in PGAPack): `improve` may
// change an individual in place (a repair or a local search) and returns its
// evaluation; it replaces `evaluate` for every new individual (Lamarckian). With
// no_duplicates, an improved child equal to a member is dropped.
//
// Deterministic for a seed: every random draw comes from one std::mt19937_64 on
// the calling thread; evaluations and improvements (pure functions) may run on 2
// threads, with results written by index, so the outcome does not depend on `threads`.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/enum_table.hpp"

namespace gw {

using BitString = std::vector<std::uint8_t>;  ///< one 0/1 per gene

enum class GaStopCriterion { Generations, Stability, TooSimilar, Threshold };
inline constexpr auto kGaStopCriterionTable =
    makeEnumTable<GaStopCriterion>("ga_stop", {{GaStopCriterion::Generations, "generations"},
                                               {GaStopCriterion::Stability, "stability"},
                                               {GaStopCriterion::TooSimilar, "similar"},
                                               {GaStopCriterion::Threshold, "threshold"}});
constexpr const auto& enumTable(GaStopCriterion) { return kGaStopCriterionTable; }
const char* name(GaStopCriterion c);  ///< "generations", "stability", "similar", "threshold"
GaStopCriterion gaStopCriterionFromName(const std::string& s);  ///< throws ParameterError

struct GaParams {
  int population = 500;       ///< table 4.5: [100, 1000], default 500
  int max_generations = 100;  ///< table 4.5: 100 and [200, 2000], default 100
  GaStopCriterion stop = GaStopCriterion::Generations;
  int stability_generations = 100;    ///< Stability: generations without change of the best
  double similarity_fraction = 0.95;  ///< TooSimilar: share of equal evaluations
  double replace_fraction = 0.1;      ///< children per generation / population
  double crossover_prob = 0.85;
  bool no_duplicates = true;  ///< PGAPack default false (thesisSetting())
  double mutation_prob = -1;  ///< per bit; < 0 means 1 / length
  std::uint64_t seed = 1;
  int threads = 2;  ///< 1 or 2 evaluation threads (same result; 1 where threads do not pay)
};

struct GaGeneration {
  double best = 0, mean = 0;  ///< evaluation of the best individual and population mean
  bool operator==(const GaGeneration&) const = default;
};

struct GaResult {
  BitString best;
  double best_value = 0;
  int generations = 0;                ///< generations run (0 = only the initial population)
  std::string stop_reason;            ///< which criterion ended the run
  std::vector<GaGeneration> history;  ///< index 0 = initial population
};

using GaEvaluate = std::function<double(const BitString&)>;
/// Improves an individual in place and returns its evaluation (a pure function of the input).
using GaImprove = std::function<double(BitString&)>;
using GaThreshold = std::function<bool(const BitString&, double value)>;
/// Called after each generation (history so far); return false to cancel.
using GaProgress = std::function<bool(const GaResult&)>;

/// Runs the GA. `initial` gives the first population (all of the same length;
/// its size is the population size). Throws std::invalid_argument when empty.
GaResult runGenetic(std::vector<BitString> initial, const GaEvaluate& evaluate, const GaParams& params,
                    const GaThreshold& threshold = {}, const GaProgress& progress = {},
                    const GaImprove& improve = {});

}  // namespace gw
