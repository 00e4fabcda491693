#pragma once
// A synthetic Jacquard-format dataset with known answers (used by the benchmark's
// core and GUI tests): view i is a bar (length 200, width 30 px, axis along u,
// centre (200 + 10 i, 150) px) of gray 235 on a floor of gray 170 with seeded
// noise, its true mask, and 11 ground-truth grasps across the bar's middle
// (u = centre +- 0..50 px every 10 px, theta -90 deg, opening 40, jaw 20 px).
#include <string>

namespace gw::test {

/// Writes view `i` as `<dir>/<i>_bar_{RGB,mask}.png` and `<i>_bar_grasps.txt`.
void writeBarView(const std::string& dir, int i);

/// A fresh temporary folder holding views 0 .. views-1.
std::string barDataset(int views);

}  // namespace gw::test
