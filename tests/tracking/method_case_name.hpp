#pragma once
// TEST_P case names for sweeps over the translation method: "moments",
// "homography_first", "homography_previous".
#include <gtest/gtest.h>
#include <string>
#include <utility>

#include "tracking/tracking_params.hpp"

namespace gw::test {

inline std::string methodCaseName(
    const ::testing::TestParamInfo<std::pair<TranslationMethod, HomographyReference>>& info) {
  if (info.param.first == TranslationMethod::Moments) return "moments";
  return info.param.second == HomographyReference::First ? "homography_first" : "homography_previous";
}

}  // namespace gw::test
