#pragma once
// TEST_P case names for sweeps over the translation method: "moments",
// "homography_first", "homography_previous"; and the printed parameter of such
// sweeps (gtest's "GetParam() = ..."), "(moments, first)" instead of raw bytes.
#include <gtest/gtest.h>
#include <string>
#include <utility>

#include "tracking/tracking_params.hpp"

namespace gw {

/// Found by argument-dependent lookup when gtest prints a parameter holding these enums.
inline void PrintTo(TranslationMethod m, std::ostream* os) { *os << name(m); }
inline void PrintTo(HomographyReference r, std::ostream* os) { *os << name(r); }

}  // namespace gw

namespace gw::test {

inline std::string methodCaseName(
    const ::testing::TestParamInfo<std::pair<TranslationMethod, HomographyReference>>& info) {
  if (info.param.first == TranslationMethod::Moments) return "moments";
  return info.param.second == HomographyReference::First ? "homography_first" : "homography_previous";
}

}  // namespace gw::test
