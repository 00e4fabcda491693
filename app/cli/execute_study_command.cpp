// grasp-cli execute-study IMAGE...|DIR [--csv FILE|-] [--markdown FILE|-] [--jobs N]:
// the criteria-versus-outcome study (evaluation/execution_study.hpp). Perception and
// grasp search as `grasp-cli search` (same batch code path), then every squeezing
// candidate is closed once by the execution simulator; the contingency table of
// failed criteria (alpha, beta, gamma, opening) against the outcome is printed as
// Markdown, one CSV row per candidate with --csv.
#include <algorithm>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "evaluation/batch_search.hpp"
#include "evaluation/execution_study.hpp"
#include "options.hpp"

namespace gw::cli {
namespace {

struct StudyOptions {
  std::vector<std::string> images;
  std::string csv, markdown = "-";
  long jobs = 0;
  std::unique_ptr<ParameterOptions> params;
};

std::string csvRows(const std::string& file, const std::vector<StudyCandidate>& cs) {
  std::ostringstream s;
  for (const StudyCandidate& c : cs) {
    s << file << "," << c.index;
    for (int k = 0; k < kStudyCriteria; ++k) s << "," << ((c.failed >> k) & 1);
    s << "," << name(c.outcome) << "," << c.quality << "\n";
  }
  return s.str();
}

int runStudy(const StudyOptions& o) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  if (o.images.empty()) throw UsageError("missing IMAGE or DIR");
  if (o.jobs < 0 || o.jobs > 256) throw UsageError("--jobs expects an integer in [1, 256]");
  ParameterSet set = rankingParameters();
  o.params->apply(set);
  BatchSearchOptions bo;
  bo.settings = ImageSearchSettings::fromParameters(set);
  bo.jobs = o.jobs > 0 ? static_cast<int>(o.jobs)
                       : std::min(2, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const std::vector<std::string> files = expandImageArguments(o.images);
  std::vector<StudyTable> tables(files.size());
  std::vector<std::string> rows(files.size());
  bo.on_result = [&](std::size_t i, const BatchSearchResult& r) {
    const ObjectDescription* obj = r.perception.selectedObject();
    if (!r.error.empty() || !obj) return;
    const std::vector<StudyCandidate> cs =
        studyCandidates(*obj, r.search, bo.settings.grasp, bo.settings.execution);
    tables[i].shapes = 1;
    for (const StudyCandidate& c : cs) tables[i].add(c);
    rows[i] = csvRows(r.file, cs);
  };
  const std::vector<BatchSearchResult> results = searchImages(files, bo);
  StudyTable all;
  int bad = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i].error.empty()) {
      ++bad;
      std::cerr << "grasp-cli execute-study: " << results[i].error << "\n";
    }
    all.merge(tables[i]);
  }
  if (bad > 0) return 2;  // no table of a partial run
  if (!o.csv.empty()) {
    std::string text = "file,candidate,fails_alpha,fails_beta,fails_gamma,fails_opening,outcome,quality\n";
    for (const std::string& r : rows) text += r;
    writeOutput(o.csv, text);
  }
  if (!o.markdown.empty()) writeOutput(o.markdown, studyMarkdown(all));
  return 0;
}

Runner defineStudy(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  app.add_option("IMAGE", o->images, "image files or folders (e.g. the MPEG-7 silhouettes)");
  app.add_option("--csv", o->csv, "one row per simulated candidate to FILE (- for stdout)")
      ->type_name("FILE|-");
  app.add_option("--markdown", o->markdown, "the contingency table as Markdown to FILE (default: stdout)")
      ->type_name("FILE|-");
  app.add_option("--jobs", o->jobs, "threads over the images (default: min(2, cores))")->check(integerText());
  o->params = std::make_unique<ParameterOptions>(app, rankingParameters().specs());
  return [o] { return runStudy(*o); };
}

const Registration executeStudyCommand{
    "execute-study",
    "criteria (alpha, beta, gamma, opening) against the simulated outcome of every candidate", &defineStudy};

}  // namespace
}  // namespace gw::cli
