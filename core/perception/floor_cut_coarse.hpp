#pragma once
// The floor model's graph cut (floor_cut.hpp) solved coarse to fine: the same energy first on
// blocks of n x n pixels, then at full resolution only in a band around the blocks' outline.
//
//  1. Coarse level: the image in blocks of n x n pixels (n = round(sqrt(w h /
//     (coarse_resolution_mp 1e6))), n >= 2), each block one vertex whose data terms are the sums
//     of its pixels' (sum_p U_p(floor), sum_p U_p(object)) and whose features are the block's
//     mean L*a*b*; the edge weight gamma n exp(-beta_c |I_b - I_b'|^2) / |b - b'| (a label change
//     between two blocks is n pixel sides long; beta_c GrabCut's beta of the block means). This is
//     the full-resolution energy restricted to labellings constant on blocks, up to the edge
//     contrast taken from the block means. The graph covers the blocks within margin_px / n of a
//     block holding a pixel with D > t / 2 (as the one-level cut's regions).
//  2. Full resolution: the pixels of the blocks next to a label change of the coarse labels
//     (the blocks whose 3 x 3 neighbourhood holds both labels, grown by one block) are solved
//     again with the full-resolution energy (floor_cut.hpp), every other pixel keeping its
//     block's label: a pixel of the band next to a fixed pixel pays their edge in its data term.
//     beta is GrabCut's over the region, estimated on every n-th row.
// A part of an object that no block keeps (a bar much thinner than n px whose sum of data terms
// loses to the block's outline) is lost; an outline anywhere within the band comes out where
// the one-level cut puts it. Deterministic.
#include <opencv2/core.hpp>

#include "perception/floor_cut.hpp"

namespace gw {

/// n = round(sqrt(w h / (coarse_mp 1e6))) when n >= 2; 1 (one level) otherwise and for
/// coarse_mp <= 0.
int cutCoarseFactor(cv::Size image, double coarse_mp);

/// The object mask (255 = object) of the energy of floor_cut.hpp solved coarse to fine on
/// blocks of n x n pixels (n >= 2).
cv::Mat1b cutObjectsCoarseToFine(const cv::Mat1f& distance, const cv::Mat3f& lab,
                                 const FloorCutParams& params, int n);

}  // namespace gw
