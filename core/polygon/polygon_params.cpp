// Field table of the polygon GA's parameters (group "contour", names ga_*).
#include "polygon/polygon_ga.hpp"

namespace gw {

PolygonGaParams PolygonGaParams::thesisSetting() {
  PolygonGaParams p;
  p.improvement = GaImprovement::None;
  p.ga.threads = 1;
  p.ga.no_duplicates = false;  // PGAPack's default
  return p;
}

const ParamTable<PolygonGaParams>& PolygonGaParams::table() {
  using F = ParamFields<PolygonGaParams>;
  using P = PolygonGaParams;
  auto ga = [](auto member) {
    return [member](auto& s) -> auto& { return s.ga.*member; };
  };
  static const ParamTable<PolygonGaParams> t(
      "contour",
      {
          F::choice("ga_error", &P::error, kPolygonErrorFunctionTable,
                    "GA error function: E2 (px^2), Einf (px) or Eo = E2 n_d / N^2 (table 4.5: eo)"),
          F::choice("ga_evaluation", &P::evaluation, kPolygonEvaluationTable,
                    "GA evaluation: error(), error_nd() (vertex budget) or nd_error() (error budget)"),
          F::real("ga_nd_threshold_fraction", &P::nd_threshold_fraction, 0.01, 1, "of N",
                  "vertex threshold T_nd as a fraction of the contour points (table 4.5: N/5)"),
          F::integer("ga_nd_threshold", &P::nd_threshold, 0, 100000, "vertices",
                     "vertex threshold T_nd in vertices; 0 = use ga_nd_threshold_fraction"),
          F::real("ga_error_threshold", &P::error_threshold, 0, 1e9, "error units",
                  "error threshold T_E, in the units of ga_error (table 4.5: 0.05)"),
          F::choice("ga_initial", &P::initial, kGaInitialPopulationTable,
                    "initial population: random bits or the mutated non-zero-curvature seed individual"),
          F::real("ga_seed_mutation_prob", &P::seed_mutation_prob, 0, 1, "",
                  "per-bit mutation probability of the seed individual's copies (table 4.5: 0.1)"),
          F::choice("ga_improvement", &P::improvement, kGaImprovementTable,
                    "local improvement of new individuals: repair to T_nd + vertex shift, or none (thesis)"),
          F::integer("ga_population", ga(&GaParams::population), 2, 100000, "individuals",
                     "population size (table 4.5: [100, 1000], 500)"),
          F::integer("ga_generations", ga(&GaParams::max_generations), 0, 1000000, "generations",
                     "maximum number of generations (table 4.5: 100)"),
          F::choice("ga_stop", ga(&GaParams::stop), kGaStopCriterionTable,
                    "stopping criterion besides the generation limit (thesis 4.3.2)"),
          F::integer("ga_stability_generations", ga(&GaParams::stability_generations), 1, 1000000,
                     "generations", "stability: generations without a better best individual"),
          F::real("ga_similarity_fraction", ga(&GaParams::similarity_fraction), 0.01, 1, "",
                  "population too similar: share of individuals with one evaluation value"),
          F::real("ga_replace_fraction", ga(&GaParams::replace_fraction), 0.001, 1, "",
                  "children per generation as a fraction of the population (steady state)"),
          F::real("ga_crossover_prob", ga(&GaParams::crossover_prob), 0, 1, "",
                  "two-point crossover probability"),
          F::real("ga_mutation_prob", ga(&GaParams::mutation_prob), -1, 1, "",
                  "bit-flip probability per bit; < 0 = 1 / N"),
          F::boolean("ga_no_duplicates", ga(&GaParams::no_duplicates),
                     "a child equal to a member is mutated again (improved: dropped)"),
          F::integer("ga_seed", ga(&GaParams::seed), 0, 9007199254740991LL, "", "random seed"),
          F::integer("ga_threads", ga(&GaParams::threads), 1, 2, "threads",
                     "evaluation threads (same result; 1 where threads do not pay)"),
      });
  return t;
}

std::vector<ParamSpec> PolygonGaParams::specs() { return table().specs(); }
PolygonGaParams PolygonGaParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void PolygonGaParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

}  // namespace gw
