#pragma once
// Jacquard-like composites with a known mask, for measuring segmentation on shapes and colours
// nobody tuned on: a silhouette (e.g. MPEG-7) painted onto a real floor, seen as a box in
// perspective (a top face and a darker side band), with a faint soft shadow, pixel noise and a
// slight blur. Seeded: the same seed gives the same image.
#include <cstdint>
#include <opencv2/core.hpp>

namespace gw::test {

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

}  // namespace gw::test
