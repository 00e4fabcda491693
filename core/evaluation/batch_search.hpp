#pragma once
// Batch grasp search: perception + grasp search on many image files in one
// process, on several threads (grasp-cli search IMAGE... | FOLDER).
#include <string>
#include <vector>

#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

/// Files of the arguments, in order: a folder gives its image files
/// (sources/image_sources.hpp listImageFiles: natural order, GIF included),
/// anything else is taken as a file. InputError for a folder without images.
std::vector<std::string> expandImageArguments(const std::vector<std::string>& args);

struct BatchSearchOptions {
  PerceptionParams perception;
  GraspParams grasp;
  int jobs = 2;  ///< threads (OpenCV's own threads are off meanwhile)
};

struct BatchSearchResult {
  std::string file;
  std::string error;  ///< InputError message when the file could not be read ("" otherwise)
  PerceptionResult perception;
  GraspSearchResult search;
  double time_us = 0;  ///< perception + search (reading excluded)
};

/// Reads and searches every file; results in the order of `files`. Never throws
/// for a bad file: its result carries the error.
std::vector<BatchSearchResult> searchImages(const std::vector<std::string>& files,
                                            const BatchSearchOptions& options);

}  // namespace gw
