#include "evaluation/batch_search.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "common/error.hpp"
#include "common/image_file.hpp"
#include "sources/image_sources.hpp"

namespace gw {

std::vector<std::string> expandImageArguments(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    std::error_code ec;
    if (!std::filesystem::is_directory(a, ec)) {
      out.push_back(a);
      continue;
    }
    const std::vector<std::string> files = listImageFiles(a);
    if (files.empty()) throw InputError(a, "no image files (png, jpg, bmp, tif, pgm, ppm, webp, gif)");
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

namespace {

void searchOne(const std::string& file, const BatchSearchOptions& o, BatchSearchResult& r) {
  r.file = file;
  cv::Mat image;
  try {
    image = readImageFile(file);
  } catch (const Error& e) {
    r.error = e.what();
    return;
  }
  const ImageSearchSettings& st = o.settings;
  const auto t0 = std::chrono::steady_clock::now();
  perceiveInto(image, st.perception, r.perception);
  r.search = searchPerceived(image, r.perception, st);
  r.time_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  r.objects = graspEveryObject(r.perception, r.search, st.grasp, st.execution, st.ranking);
  // The batch keeps only what the JSON needs: drop the image buffers.
  r.perception.binarization.mask.release();
  r.perception.binarization.gray.release();
  r.perception.segmentation.floor = FloorSegmentationResult{};
}

}  // namespace

std::vector<BatchSearchResult> searchImages(const std::vector<std::string>& files,
                                            const BatchSearchOptions& o) {
  std::vector<BatchSearchResult> out(files.size());
  std::atomic<std::size_t> next{0};
  const int saved = cv::getNumThreads();
  cv::setNumThreads(o.jobs > 1 ? 1 : saved);
  auto worker = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      searchOne(files[i], o, out[i]);
      if (o.on_result) o.on_result(i, out[i]);
    }
  };
  const int n = std::clamp(o.jobs, 1, std::max(1, static_cast<int>(files.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  cv::setNumThreads(saved);
  return out;
}

}  // namespace gw
