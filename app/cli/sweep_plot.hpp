#pragma once
// grasp-cli sweep --png: the robustness plots drawn with OpenCV (no Qt in the CLI).
// Closed loop: convergence rate against noise (one line per lambda), histogram of
// frames to converge, start poses (x, y in mm from the scene's start) coloured by
// outcome. Grasp search: success rate and median quality against noise (one line per blur).
#include <string>
#include <vector>

#include "pipeline/robustness_sweep.hpp"
#include "pipeline/search_robustness.hpp"

namespace gw::cli {

/// Writes the three closed-loop panels side by side (1500 x 500 px PNG, atomically).
void writeRobustnessPng(const std::string& path, const RobustnessOptions& o,
                        const std::vector<RobustnessSetting>& table, const std::vector<SweepRun>& runs);
/// Writes the two grasp-search panels (1000 x 500 px PNG, atomically).
void writeSearchPng(const std::string& path, const SearchRobustnessOptions& o,
                    const std::vector<SearchSetting>& table);

}  // namespace gw::cli
