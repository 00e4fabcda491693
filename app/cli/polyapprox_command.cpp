// grasp-cli polyapprox (IMAGE | POINTS.txt) --method ga|optimal|dp
// [--vertices N | --max-error E] [--seed S] [--json FILE|-]: polygonal
// approximation of a contour (thesis 4.3) by the genetic algorithm or a
// baseline; prints vertices, n_d, E2, Einf, Eo, generations and time.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "contour_input.hpp"
#include "options.hpp"
#include "perception/perception.hpp"
#include "polyapprox_run.hpp"

namespace gw::cli {
namespace {

Runner definePolyapprox(CLI::App& app) {
  auto o = std::make_shared<PolyapproxOptions>();
  app.add_option("INPUT", o->inputs, "image or points file (one 'x y' per line)");
  app.add_option("--method", o->method,
                 "genetic algorithm (thesis 4.3), optimal DP (min E2) or Douglas-Peucker")
      ->type_name("ga|optimal|dp");
  app.add_option("--vertices", o->vertices,
                 "vertex budget n_d (ga: error_nd(); optimal: exactly N; dp: <= N)")
      ->type_name("N");
  app.add_option("--max-error", o->max_error,
                 "error threshold (ga: nd_error() on --error; optimal: E2 px^2; dp: tolerance px)")
      ->type_name("E");
  app.add_option("--setting", o->setting,
                 "GA setting: improved (repair + vertex shift) or thesis (table 4.5, plain GA)")
      ->type_name("improved|thesis");
  app.add_option("--json", o->json, "write the result as JSON to FILE (- for stdout)")->type_name("FILE|-");
  o->params = std::make_unique<ParameterOptions>(app, polyapproxSpecs());
  for (const auto& [option, name] : {std::pair{"error", "ga_error"},
                                     {"population", "ga_population"},
                                     {"generations", "ga_generations"},
                                     {"init", "ga_initial"},
                                     {"stop", "ga_stop"},
                                     {"threads", "ga_threads"},
                                     {"seed", "ga_seed"},
                                     {"improvement", "ga_improvement"}})
    o->params->alias(option, name);
  return [o] {
    if (o->params->listRequested()) {
      o->params->print(std::cout);
      return 0;
    }
    requirePositionals(o->inputs, 1, "missing IMAGE or POINTS.txt", "one IMAGE or POINTS.txt");
    ParameterSet set(polyapproxSpecs());
    applyPolyapproxPresets(*o, set);
    o->params->apply(set);
    const auto points = loadContourInput(o->inputs[0], set);
    const PolygonApprox a = runPolyapprox(points, *o, PolygonGaParams::fromParameters(set));
    const nlohmann::json j = polyapproxJson(a, o->inputs[0], points.size());
    if (!o->json.empty()) writeOutput(o->json, j.dump(2) + "\n");
    if (o->json != "-") std::cout << polyapproxSummary(a, o->inputs[0]) << "\n";
    return 0;
  };
}

const Registration polyapproxCommand{
    "polyapprox", "polygonal approximation of a contour: GA (thesis 4.3), optimal, Douglas-Peucker",
    &definePolyapprox};

}  // namespace
}  // namespace gw::cli
