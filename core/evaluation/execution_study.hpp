#pragma once
// The criteria-versus-outcome study (grasp-cli execute-study): for every
// squeezing candidate the grasp search returns on an object (all refined
// grasps, stable or not), which of the thesis's stability criteria (5.2.6:
// alpha, beta, gamma; the gripper's opening range) it passes, and what the
// planar execution simulator (core/execution) says happens when the jaws close
// on it (holds, slips, blocked, misses). One simulation per candidate, no
// perturbation (deterministic), friction mu = frictionFor(exec, beta_deg).
#include <array>
#include <string>
#include <vector>

#include "execution/execution.hpp"
#include "grasp/grasp.hpp"

namespace gw {

/// Criterion groups of the study, bit i of a failure pattern.
enum StudyCriterion {
  kStudyAlpha = 0,
  kStudyBeta = 1,
  kStudyGamma = 2,
  kStudyOpening = 3,
  kStudyCriteria = 4
};
/// "alpha", "beta", "gamma", "opening".
const char* studyCriterionName(int c);

struct StudyCandidate {
  int index = 0;   ///< in GraspSearchResult::grasps
  int failed = 0;  ///< bit mask over StudyCriterion: alpha1|alpha2, beta1|beta2, gamma, opening_min|max
  ExecutionOutcome outcome = ExecutionOutcome::Misses;
  double quality = 0;  ///< the search's global quality
};

/// Counts by failure pattern (16) and outcome (4, enum order).
struct StudyTable {
  std::array<std::array<long, 4>, 16> counts{};
  long shapes = 0, candidates = 0;
  void add(const StudyCandidate& c);
  void merge(const StudyTable& other);
  long total(int pattern) const;
  long outcomeCount(int pattern, ExecutionOutcome o) const;
};

/// The failure pattern of a candidate's evaluation (bits above).
int studyFailurePattern(const GraspEvaluation& e);

/// Simulates every squeezing grasp of `search` on `obj` (expansion grasps are skipped:
/// the simulator closes the jaws).
std::vector<StudyCandidate> studyCandidates(const ObjectDescription& obj, const GraspSearchResult& search,
                                            const GraspParams& grasp, const ExecutionParams& exec);

/// The contingency table as Markdown: one row per failure pattern seen, then per
/// criterion the share that holds when it passes / fails / fails alone.
std::string studyMarkdown(const StudyTable& t);

}  // namespace gw
