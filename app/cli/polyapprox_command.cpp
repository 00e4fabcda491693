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
  app.add_option("--error", o->error, "GA error function (table 4.5 default eo)")->type_name("e2|einf|eo");
  app.add_option("--population", o->population, "GA individuals (table 4.5: 500)")->type_name("N");
  app.add_option("--generations", o->generations, "GA generations (table 4.5: 100)")->type_name("N");
  app.add_option("--init", o->init, "GA initial population")->type_name("random|seed");
  app.add_option("--stop", o->stop, "GA stopping criterion")
      ->type_name("generations|stability|similar|threshold");
  app.add_option("--threads", o->threads, "GA evaluation threads (same result)")->type_name("1|2");
  app.add_option("--seed", o->seed, "GA random seed")->type_name("S");
  app.add_option("--json", o->json, "write the result as JSON to FILE (- for stdout)")->type_name("FILE|-");
  o->params = std::make_unique<ParameterOptions>(app, PerceptionParams::specs());
  return [o] {
    if (o->params->listRequested()) {
      o->params->print(std::cout);
      return 0;
    }
    requirePositionals(o->inputs, 1, "missing IMAGE or POINTS.txt", "one IMAGE or POINTS.txt");
    ParameterSet set(PerceptionParams::specs());
    o->params->apply(set);
    const auto points = loadContourInput(o->inputs[0], set);
    const PolygonApprox a = runPolyapprox(points, *o);
    const nlohmann::json j = polyapproxJson(a, o->inputs[0], points.size());
    if (!o->json.empty()) writeOutput(o->json, j.dump(2) + "\n");
    if (o->json != "-") std::cout << polyapproxSummary(a, o->inputs[0]) << "\n";
    return 0;
  };
}

const Registration reg{"polyapprox",
                       "polygonal approximation of a contour: GA (thesis 4.3), optimal, Douglas-Peucker",
                       &definePolyapprox};

}  // namespace
}  // namespace gw::cli
