#include "pipeline/search_robustness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/image_file.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/binarization.hpp"
#include "perception/perception.hpp"
#include "pipeline/sweep_stats.hpp"
#include "pipeline/work_pool.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {

namespace {
using sweep_stats::num;
using sweep_stats::quantile;

struct Search {
  PerceptionParams pp;
  GraspParams gp;
  const Grasp* run(const cv::Mat& img, GraspSearchResult& res, std::string& status) const {
    const PerceptionResult per = perceive(img, pp);
    if (per.status != PerceptionStatus::Ok) {
      status = toString(per.status);
      return nullptr;
    }
    res = searchSelected(per, gp);
    status = name(res.status);
    return res.selectedGrasp();
  }
};

double shiftPx(const Grasp& g, const Grasp* ref) {
  if (!ref) return NAN;
  auto d = [](cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); };
  return std::min(std::max(d(g.p1_px, ref->p1_px), d(g.p2_px, ref->p2_px)),
                  std::max(d(g.p1_px, ref->p2_px), d(g.p2_px, ref->p1_px)));
}
}  // namespace

std::string SearchRobustnessOptions::validate() const {
  if (input_path.empty()) return "no image or scene given";
  if (runs < 1) return "--runs must be >= 1, got " + std::to_string(runs);
  if (noise_gray.empty() || blur_px.empty()) return "--noise and --blur need at least one level each";
  for (double n : noise_gray)
    if (!(n >= 0 && n <= 100)) return "--noise: " + num(n) + " is outside 0..100 gray levels";
  for (double b : blur_px)
    if (!(b >= 0 && b <= 10)) return "--blur: " + num(b) + " px is outside 0..10 px";
  if (jobs < 1) return "--jobs must be >= 1";
  return {};
}

cv::Mat searchBaseImage(const std::string& path) {
  if (path.size() > 5 && path.substr(path.size() - 5) == ".json") {
    Scene scene = loadScene(path);
    scene.render.noise_sigma_gray = 0;
    scene.render.blur_sigma_px = 0;
    SimulatedWorld world(scene);
    const std::optional<StereoFrame> f = world.next();
    if (!f || f->left.empty()) throw InputError(path, "the scene renders no image");
    return convertToGray8(f->left).clone();
  }
  const cv::Mat img = readImageFile(path);  // names the file and the problem (InputError)
  return convertToGray8(img).clone();
}

std::vector<SearchRun> runSearchRobustness(const SearchRobustnessOptions& o, const ParameterSet& params,
                                           const std::atomic<bool>* cancel,
                                           const std::function<void(int, int)>& progress) {
  const cv::Mat base = searchBaseImage(o.input_path);
  Search search{PerceptionParams::fromParameters(params), GraspParams::fromParameters(params)};
  GraspSearchResult clean;
  std::string clean_status;
  const Grasp* ref = search.run(base, clean, clean_status);
  std::vector<SearchRun> runs;
  for (double noise : o.noise_gray)
    for (double blur : o.blur_px)
      for (int k = 0; k < o.runs; ++k) {
        SearchRun r;
        r.seed = o.seed + runs.size();
        r.noise_gray = noise;
        r.blur_px = blur;
        runs.push_back(r);
      }
  const int n = static_cast<int>(runs.size());
  auto item = [&](int i) {
    SearchRun& r = runs[static_cast<std::size_t>(i)];
    cv::Mat img;
    if (r.blur_px > 0)
      cv::GaussianBlur(base, img, cv::Size(), r.blur_px);
    else
      img = base.clone();
    cv::Mat noisy(img.size(), CV_64F);
    std::mt19937_64 rng(r.seed);
    std::normal_distribution<double> N(0, r.noise_gray > 0 ? r.noise_gray : 1);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x)
        noisy.at<double>(y, x) = img.at<uchar>(y, x) + (r.noise_gray > 0 ? N(rng) : 0.0);
    noisy.convertTo(img, CV_8U);  // saturating
    GraspSearchResult res;
    const Grasp* g = search.run(img, res, r.status);
    r.candidates = static_cast<int>(res.grasps.size());
    r.success = g != nullptr;
    if (g) {
      r.quality = g->eval.quality;
      r.shift_px = shiftPx(*g, ref);
    }
  };
  const std::vector<char> done = runPool(n, o.jobs, item, cancel, progress);
  std::vector<SearchRun> kept;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (done[i]) kept.push_back(runs[i]);
  return kept;
}

std::vector<SearchSetting> summarizeSearch(const SearchRobustnessOptions& o,
                                           const std::vector<SearchRun>& runs) {
  std::vector<SearchSetting> out;
  for (double noise : o.noise_gray)
    for (double blur : o.blur_px) {
      SearchSetting s;
      s.noise_gray = noise;
      s.blur_px = blur;
      std::vector<double> q, shift;
      for (const SearchRun& r : runs) {
        if (r.noise_gray != noise || r.blur_px != blur) continue;
        ++s.runs;
        ++s.statuses[r.status];
        if (!r.success) continue;
        ++s.successes;
        q.push_back(r.quality);
        shift.push_back(r.shift_px);
      }
      s.success_rate = s.runs ? static_cast<double>(s.successes) / s.runs : 0;
      s.quality_median = quantile(q, 0.5);
      s.shift_median_px = quantile(shift, 0.5);
      s.shift_p90_px = quantile(shift, 0.9);
      out.push_back(s);
    }
  return out;
}

std::string searchRunsCsv(const std::vector<SearchRun>& runs) {
  std::ostringstream ss;
  ss << "seed,noise_gray,blur_px,success,status,quality,shift_px,candidates\n";
  for (const SearchRun& r : runs) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%llu,%g,%g,%d,%s,%.6f,%.4f,%d\n", static_cast<unsigned long long>(r.seed),
                  r.noise_gray, r.blur_px, r.success ? 1 : 0, r.status.c_str(), r.quality, r.shift_px,
                  r.candidates);
    ss << buf;
  }
  return ss.str();
}

std::string searchTable(const std::vector<SearchSetting>& settings) {
  std::ostringstream ss;
  ss << "noise_gray blur_px runs success_% quality_median shift_median_px shift_p90_px statuses\n";
  for (const SearchSetting& s : settings) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%g %g %d %.1f %.4f %.2f %.2f ", s.noise_gray, s.blur_px, s.runs,
                  100 * s.success_rate, s.quality_median, s.shift_median_px, s.shift_p90_px);
    ss << buf << sweep_stats::countsText(s.statuses) << "\n";
  }
  return ss.str();
}

}  // namespace gw
