#pragma once
// Indices along a closed contour of n points: i mod n in [0, n).

namespace gw {

/// i mod n in [0, n) for any i (n > 0); one add or subtract for the usual -n <= i < 2n.
inline int wrapIndex(int i, int n) {
  if (i >= n)
    i -= n;
  else if (i < 0)
    i += n;
  if (i >= n || i < 0) i = ((i % n) + n) % n;
  return i;
}

}  // namespace gw
