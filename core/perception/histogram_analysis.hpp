#pragma once
// Gray-level histogram analysis of the binarization (thesis 4.2.1):
// the valley (minimum) method and Otsu's threshold. Gray levels 0-255.
#include <string>
#include <vector>

namespace gw {

struct BinarizationParams;  // perception/binarization.hpp

/// Result of the valley (minimum) analysis of a histogram.
struct ValleyAnalysis {
  bool bimodal = false;
  int threshold = -1;  ///< gray level of the minimum between the two modes
  int mode_low = -1, mode_high = -1;
  int iterations = 0;
  std::vector<double> smoothed;
  std::string message;
};

/// Histogram-valley (minimum) method (Prewitt & Mendelsohn; Glasbey 1993):
/// the histogram is smoothed by repeated 3-tap running means [1 1 1]/3
/// (edge bins replicated) until it has at most two modes (maximal runs of
/// equal bins higher than both neighbours); with exactly two modes at gray
/// levels m1 < m2 the threshold is the gray level of the minimum of the
/// smoothed histogram in (m1, m2) (middle of a flat minimum). Bimodal
/// requires two modes and valley <= bimodal_max_valley_ratio * min(h(m1), h(m2)).
/// For speed the passes run in blocks of 16 (one exact 33-tap convolution);
/// the block that reaches <= 2 modes is redone pass by pass, so the first such
/// pass is found unless the mode count dips and rises again inside a block.
/// `histogram` must have 256 bins for the fast path (any size works).
ValleyAnalysis analyzeValley(const std::vector<int>& histogram, const BinarizationParams& params);

/// Otsu's threshold t maximizing the between-class variance of {g <= t} and {g > t}.
int otsuThreshold(const std::vector<int>& histogram);

}  // namespace gw
