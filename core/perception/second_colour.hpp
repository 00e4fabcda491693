#pragma once
// Whether a region beside the threshold's object is a second colour of that object (auto
// segmentation's many-coloured check, perception.cpp) or floor blotches / a soft shadow.
#include <vector>

namespace gw {

/// Summary of a region's colour distances to the border model (sigma units, image px).
struct DistanceSpread {
  double mean = 0;    ///< mean distance
  double median = 0;  ///< 50th percentile
  double spread = 0;  ///< (q75 - q25) / median; 1e9 when the median is 0
};

/// Quartiles of `distances` (sorted in place); all 0 for none.
DistanceSpread distanceSpread(std::vector<float>& distances);

/// True when the distances look like a painted part, which is one colour: flat (spread <= 0.4)
/// and median >= 1.5 t (t = the border model's threshold, `threshold_sigma`); or far off the
/// floor on average with a moderate spread (mean >= 3 t, spread <= 0.7); or median >= 6 t. A
/// shadow or a floor blotch ramps up from the floor (a wide spread); the 6 t bound sits above
/// the medians of 1.3-2.7 t such ramps had in the session-11 composite study (README). False
/// for t <= 0 and for no distances. The rule reads distances only: a hard shadow with a flat
/// core would pass for a colour. Tests: SecondColourSweep.*,
/// SegmentationAuto.FaintSecondColourIsStillPartOfTheObject.
bool isSecondColour(const DistanceSpread& s, double threshold_sigma);

}  // namespace gw
