#pragma once
// Batch grasp search: perception + grasp search on many image files in one
// process, on several threads (grasp-cli search IMAGE... | FOLDER).
#include <functional>
#include <string>
#include <vector>

#include "evaluation/image_search.hpp"
#include "evaluation/object_grasps.hpp"
#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

/// Files of the arguments, in order: a folder gives its image files
/// (sources/image_sources.hpp listImageFiles: natural order, GIF included),
/// anything else is taken as a file. InputError for a folder without images.
std::vector<std::string> expandImageArguments(const std::vector<std::string>& args);

struct BatchSearchResult {
  std::string file;
  std::string error;  ///< InputError message when the file could not be read ("" otherwise)
  PerceptionResult perception;
  GraspSearchResult search;
  /// Every object found, each with its own first-ranked grasp (object_grasps.hpp); the selected
  /// one's is `search`'s.
  std::vector<ObjectGrasp> objects;
  double time_us = 0;  ///< perception + search of the selected object (reading and the others excluded)
};

struct BatchSearchOptions {
  ImageSearchSettings settings;  ///< what each image is searched with (image_search.hpp)
  int jobs = 2;                  ///< threads (OpenCV's own threads are off meanwhile)
  /// When set, called on the worker thread with each result as soon as it is complete
  /// (e.g. to format it: the formatting then runs on every thread too).
  std::function<void(std::size_t index, const BatchSearchResult& result)> on_result;
};

/// Reads and searches every file; results in the order of `files`. Never throws
/// for a bad file: its result carries the error.
std::vector<BatchSearchResult> searchImages(const std::vector<std::string>& files,
                                            const BatchSearchOptions& options);

}  // namespace gw
