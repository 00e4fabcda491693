#include "perception/segmenter_registry.hpp"

#include <array>

#include "common/error.hpp"

namespace gw {

namespace {

/// One row per method; its order and values are those of kSegmentationMethodTable.
constexpr SegmenterRow kSegmenterRows[] = {
    {SegmentationMethod::Auto, &makeAutoSegmenter},
    {SegmentationMethod::Threshold, &makeThresholdSegmenter},
    {SegmentationMethod::FloorModel, &makeFloorModelSegmenter},
};
constexpr std::size_t kMethods = std::size(kSegmenterRows);

constexpr bool rowsFollowTheEnumTable() {
  if (kMethods != kSegmentationMethodTable.entries.size()) return false;
  for (std::size_t i = 0; i < kMethods; ++i)
    if (kSegmenterRows[i].method != kSegmentationMethodTable.entries[i].value) return false;
  return true;
}
static_assert(rowsFollowTheEnumTable(),
              "kSegmenterRows needs one row per kSegmentationMethodTable entry, in the same order");

const std::array<std::unique_ptr<Segmenter>, kMethods>& instances() {
  static const std::array<std::unique_ptr<Segmenter>, kMethods> all = [] {
    std::array<std::unique_ptr<Segmenter>, kMethods> a;
    for (std::size_t i = 0; i < kMethods; ++i) a[i] = kSegmenterRows[i].make();
    return a;
  }();
  return all;
}

}  // namespace

std::span<const SegmenterRow> segmenterRows() { return kSegmenterRows; }

const Segmenter& segmenterFor(SegmentationMethod m) {
  for (std::size_t i = 0; i < kMethods; ++i)
    if (kSegmenterRows[i].method == m) return *instances()[i];
  throw ParameterError("segmentation_method: value " + std::to_string(static_cast<int>(m)) +
                       " is not one of " + kSegmentationMethodTable.choicesText());
}

const Segmenter& segmenterNamed(std::string_view name) {
  return segmenterFor(kSegmentationMethodTable.parse(name));
}

std::string segmentationMethodsHelp() {
  std::string s = "Segmentation method:";
  for (std::size_t i = 0; i < kMethods; ++i)
    s += std::string(i ? ";" : "") + " " + instances()[i]->name() + " = " + instances()[i]->description();
  return s;
}

}  // namespace gw
