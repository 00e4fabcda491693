#pragma once
// Whether a region beside the threshold's object is a second colour of that object (auto
// segmentation's many-coloured check, perception.cpp) or floor blotches / a soft shadow.
#include <opencv2/core.hpp>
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
/// The far rule of isSecondColour() alone: median >= 6 t (t > 0).
bool isFarFromTheFloor(const DistanceSpread& s, double threshold_sigma);

/// What mergeOtherPolarity() added.
struct OtherPolarityMerge {
  int regions = 0;           ///< regions of the other polarity merged
  long area_px = 0;          ///< their pixels outside the kept mask
  DistanceSpread distances;  ///< of the largest merged region's pixels (other polarity's distance)
  cv::Mat1b merged;          ///< 255 = the merged regions (whole), empty when none
};

/// A flat region darker than the floor beside an object is a part of it, not its shadow, when its
/// median lies at least this far below the floor model, L* units: about twice the soft shadows of
/// the dev views (the cap's 185 -> 160 gray, ~9 L*; the ladder's 180 -> 163, ~7 L*).
constexpr double kDarkPartMinDropLstar = 20.0;

/// The border model keeps one polarity (brighter or darker than the floor) so that a bright
/// object's shadow is not object. An object with a part brighter and a part darker than the floor
/// (a white and black toy) then loses a part. This adds to `mask` (255 = object) every region of
/// `other_mask` (the other polarity's mask) that lies within `gap_px` of the largest region of
/// `mask`, has at least `min_area_px` pixels outside `mask`, and whose pixels outside `mask` are
/// a second colour: isSecondColour() on `other_distance` (sigmas) with threshold
/// `other_threshold_sigma` (flat distances, not a shadow's ramp). When the other polarity is the
/// darker one (`drop_lstar` not empty: how far each pixel lies below the floor model, L* units),
/// where a flat shadow would pass, the region needs isFarFromTheFloor() or a median drop of at
/// least kDarkPartMinDropLstar. Tests: BorderModelBothPolarities.*.
OtherPolarityMerge mergeOtherPolarity(cv::Mat1b& mask, const cv::Mat1b& other_mask,
                                      const cv::Mat1f& other_distance, double other_threshold_sigma,
                                      const cv::Mat1f& drop_lstar, int gap_px, double min_area_px);

}  // namespace gw
