#include "evaluation/execution_study.hpp"

#include <cstdio>
#include <sstream>

#include "execution/grasp_execution.hpp"

namespace gw {

const char* studyCriterionName(int c) {
  static const char* const names[kStudyCriteria] = {"alpha", "beta", "gamma", "opening"};
  return c >= 0 && c < kStudyCriteria ? names[c] : "?";
}

int studyFailurePattern(const GraspEvaluation& e) {
  int mask = 0;
  for (const CriterionCheck& c : e.checks) {
    if (!c.failed) continue;
    switch (c.criterion) {
      case Criterion::Alpha1:
      case Criterion::Alpha2:
        mask |= 1 << kStudyAlpha;
        break;
      case Criterion::Beta1:
      case Criterion::Beta2:
        mask |= 1 << kStudyBeta;
        break;
      case Criterion::Gamma:
        mask |= 1 << kStudyGamma;
        break;
      case Criterion::OpeningMin:
      case Criterion::OpeningMax:
        mask |= 1 << kStudyOpening;
        break;
      default:  // jaw fit: report-only, not one of the thesis's criteria
        break;
    }
  }
  return mask;
}

void StudyTable::add(const StudyCandidate& c) {
  ++counts[static_cast<std::size_t>(c.failed & 15)][static_cast<std::size_t>(c.outcome)];
  ++candidates;
}

void StudyTable::merge(const StudyTable& o) {
  for (std::size_t p = 0; p < 16; ++p)
    for (std::size_t k = 0; k < 4; ++k) counts[p][k] += o.counts[p][k];
  shapes += o.shapes;
  candidates += o.candidates;
}

long StudyTable::total(int pattern) const {
  long n = 0;
  for (long v : counts[static_cast<std::size_t>(pattern & 15)]) n += v;
  return n;
}

long StudyTable::outcomeCount(int pattern, ExecutionOutcome o) const {
  return counts[static_cast<std::size_t>(pattern & 15)][static_cast<std::size_t>(o)];
}

std::vector<StudyCandidate> studyCandidates(const ObjectDescription& obj, const GraspSearchResult& search,
                                            const GraspParams& grasp, const ExecutionParams& exec) {
  std::vector<StudyCandidate> out;
  ExecutionParams ep = exec;
  ep.samples = 0;
  ep.record_trace = false;
  ep.mu = frictionFor(exec, grasp.beta_deg);
  const ExecutionObject object = ExecutionObject::fromDescription(obj);
  const GripperProfile gripper = gripperOf(grasp);
  for (std::size_t i = 0; i < search.grasps.size(); ++i) {
    const Grasp& g = search.grasps[i];
    if (g.type != GraspType::Squeezing) continue;
    StudyCandidate c;
    c.index = static_cast<int>(i);
    c.failed = studyFailurePattern(g.eval);
    c.quality = g.eval.quality;
    c.outcome = simulateExecution(object, executionGraspOf(g, grasp), gripper, ep).outcome;
    out.push_back(c);
  }
  return out;
}

namespace {

std::string patternName(int p) {
  if (p == 0) return "passes all";
  std::string s = "fails";
  for (int c = 0; c < kStudyCriteria; ++c)
    if (p & (1 << c)) s += std::string(s == "fails" ? " " : " + ") + studyCriterionName(c);
  return s;
}

std::string share(long k, long n) {
  if (n == 0) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1f %% (%ld/%ld)", 100.0 * static_cast<double>(k) / static_cast<double>(n),
                k, n);
  return buf;
}

}  // namespace

std::string studyMarkdown(const StudyTable& t) {
  std::ostringstream s;
  s << t.shapes << " shapes, " << t.candidates << " squeezing candidates\n\n"
    << "| criteria | candidates | holds | slips | blocked | misses | holds share |\n"
    << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (int p = 0; p < 16; ++p) {
    const long n = t.total(p);
    if (n == 0) continue;
    s << "| " << patternName(p) << " | " << n;
    for (int k = 0; k < 4; ++k)
      s << " | " << t.counts[static_cast<std::size_t>(p)][static_cast<std::size_t>(k)];
    s << " | " << share(t.outcomeCount(p, ExecutionOutcome::Holds), n) << " |\n";
  }
  s << "\n| criterion | holds when it passes | holds when it fails | holds when it alone fails | slips when "
       "it alone fails |\n|---|---:|---:|---:|---:|\n";
  for (int c = 0; c < kStudyCriteria; ++c) {
    long pass_n = 0, pass_h = 0, fail_n = 0, fail_h = 0;
    for (int p = 0; p < 16; ++p) {
      const long n = t.total(p), h = t.outcomeCount(p, ExecutionOutcome::Holds);
      ((p & (1 << c)) ? fail_n : pass_n) += n;
      ((p & (1 << c)) ? fail_h : pass_h) += h;
    }
    const int alone = 1 << c;
    s << "| " << studyCriterionName(c) << " | " << share(pass_h, pass_n) << " | " << share(fail_h, fail_n)
      << " | " << share(t.outcomeCount(alone, ExecutionOutcome::Holds), t.total(alone)) << " | "
      << share(t.outcomeCount(alone, ExecutionOutcome::Slips), t.total(alone)) << " |\n";
  }
  return s.str();
}

}  // namespace gw
