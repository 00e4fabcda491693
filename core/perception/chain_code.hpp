#pragma once
// Freeman chain codes of the 8-connected steps between pixels (image frame, px, v down):
// 0 = east, then counter-clockwise as seen on screen: 1 north-east (v - 1), 2 north,
// 3 north-west, 4 west, 5 south-west, 6 south, 7 south-east. The order cv::findContours
// and the border following (border_following.hpp) turn in.

namespace gw {

inline constexpr int kChainDu[8] = {1, 1, 0, -1, -1, -1, 0, 1};  ///< u step of code k, px
inline constexpr int kChainDv[8] = {0, -1, -1, -1, 0, 1, 1, 1};  ///< v step of code k, px

/// Code (0..7) of the step (du, dv), -1 when it is not an 8-connected unit step.
constexpr int chainCode(int du, int dv) {
  if (du < -1 || du > 1 || dv < -1 || dv > 1 || (du == 0 && dv == 0)) return -1;
  constexpr int kCode[3][3] = {{3, 4, 5}, {2, -1, 6}, {1, 0, 7}};  // [du + 1][dv + 1]
  return kCode[du + 1][dv + 1];
}

}  // namespace gw
