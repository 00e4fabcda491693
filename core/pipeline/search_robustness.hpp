#pragma once
// Robustness of the grasp search (thesis 4.2 + 5.2) against image noise and blur:
// the base image (an image file, or the left image a scene's head sees
// at its start pose, rendered without noise or blur) is blurred (Gaussian, sigma px)
// and given Gaussian noise (sigma gray levels, seeded std::mt19937_64), then perceived
// and searched with the given parameters. A run succeeds when a stable grasp is
// selected; its quality (grasp.hpp, 0 = best) and the distance of its two points to
// the grasp selected on the clean base image (px, the nearer of the two pairings) say
// how much the selection moved. Seed of run k of setting s: seed + s * runs + k.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/parameters.hpp"

namespace gw {

struct SearchRobustnessOptions {
  std::string input_path;                ///< an image, or a scene (.json)
  int runs = 20;                         ///< runs per setting (>= 1)
  std::vector<double> noise_gray{0, 4};  ///< noise sigma levels (gray levels)
  std::vector<double> blur_px{0, 1};     ///< blur sigma levels (px)
  std::uint64_t seed = 1;
  int jobs = 1;
  std::string validate() const;  ///< empty when valid, else what is wrong
};

/// The base image: the file's gray image, or a scene's left image at wMe0 (no noise,
/// no blur). InputError naming the file when it cannot be read.
cv::Mat searchBaseImage(const std::string& input_path);

struct SearchRun {
  std::uint64_t seed = 0;
  double noise_gray = 0, blur_px = 0;
  bool success = false;   ///< a stable grasp was selected
  std::string status;     ///< the search (or perception) status name
  double quality = NAN;   ///< quality of the selected grasp (0 = best)
  double shift_px = NAN;  ///< max point distance to the clean selection (px)
  int candidates = 0;     ///< grasps found (stable or not)
};

struct SearchSetting {
  double noise_gray = 0, blur_px = 0;
  int runs = 0, successes = 0;
  double success_rate = 0;                                                 ///< successes / runs (0..1)
  double quality_median = NAN, shift_median_px = NAN, shift_p90_px = NAN;  ///< successful runs
  std::map<std::string, int> statuses;                                     ///< status name -> runs
};

/// Runs every setting (noise x blur, noise-major) `runs` times on o.jobs threads with
/// `params` (perception + grasp parameters; names absent keep their defaults).
/// `progress(done, total)` after each run; stops when `cancel` is set (runs not done absent).
std::vector<SearchRun> runSearchRobustness(const SearchRobustnessOptions& o, const ParameterSet& params,
                                           const std::atomic<bool>* cancel = nullptr,
                                           const std::function<void(int, int)>& progress = {});
std::vector<SearchSetting> summarizeSearch(const SearchRobustnessOptions& o,
                                           const std::vector<SearchRun>& runs);
/// seed,noise_gray,blur_px,success,status,quality,shift_px,candidates
std::string searchRunsCsv(const std::vector<SearchRun>& runs);
std::string searchTable(const std::vector<SearchSetting>& settings);

}  // namespace gw
