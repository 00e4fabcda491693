#pragma once
// Jacquard-like composites with a known mask, for measuring segmentation and grasp choice on
// shapes and colours nobody tuned on: a silhouette (e.g. MPEG-7) painted onto a real floor, seen
// as a box in perspective from a camera above the image centre (a top face = the base scaled
// by 1 + h about the centre, h in [0.01, 0.06], and the side band the sweep covers, 0.6-0.9 as
// bright), with a soft shadow (offset 5-20 px, blur 4-10 px, 3-8 % darker), pixel noise
// (sigma 2 gray) and a 0.8 px blur. Frames: image px. Seeded: the same seed gives the same
// image (test CompositeCli.SameSeedSameViews).
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "evaluation/grasp_predictor.hpp"

namespace gw {

/// How the composite's object is painted.
enum class CompositePaint {
  Uniform,   ///< one random colour
  Light,     ///< white / light gray, near a light floor
  TwoParts,  ///< two random colours split by a random line
  Dark,      ///< one dark colour
};

struct Composite {
  cv::Mat3b image;  ///< BGR, the floor's size
  cv::Mat1b truth;  ///< 255 = object (top face, side band and base)
  CompositePaint paint = CompositePaint::Uniform;
};

/// The floor of `rgb` with the object `mask` (and a wide margin around it, its shadow) filled
/// from other parts of the same floor, their low frequencies matched to the surroundings.
cv::Mat3b floorWithoutObject(const cv::Mat3b& rgb, const cv::Mat1b& mask);

/// `silhouette` (255 = shape, any size) scaled to a longest side of 150-450 px, turned and
/// placed near the centre of `floor` (rotated and mirrored at random), painted by `paint`.
Composite makeComposite(const cv::Mat1b& silhouette, const cv::Mat3b& floor, CompositePaint paint,
                        std::uint64_t seed);

/// A Jacquard-format dataset of composites (evaluation/jacquard_dataset.hpp).
struct CompositeDatasetOptions {
  int views = 60;          ///< views written, 0 .. views-1
  std::uint64_t seed = 1;  ///< view i uses seed + i
  int truth_grasps = 5;    ///< "ground truth" per view: the best grasps found from the true mask
};

/// Writes view i as `<out>/<i>_<silhouette stem>_{RGB,mask}.png` and `_grasps.txt`: silhouette
/// i * 97 mod n (of the sorted list), floor i mod m, paint i mod 4. The grasps file holds the
/// first `truth_grasps` rectangles that `predictor` (its input forced to the mask) ranks on the
/// true mask, each with jaw = opening / 2, so that the rectangle metric scores "the image leads
/// to the grasp the mask does". InputError naming the file for an unreadable silhouette or a
/// folder that cannot be written. Returns the views written.
int writeCompositeDataset(const std::vector<std::string>& silhouette_paths,
                          const std::vector<cv::Mat3b>& floors, const std::string& out,
                          const CompositeDatasetOptions& options, const PredictorOptions& predictor);

}  // namespace gw
