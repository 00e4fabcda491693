#pragma once
// The table of segmentation methods: one row per SegmentationMethod, in the order of
// kSegmentationMethodTable (a compile-time check in segmenter_registry.cpp), mapping the
// method to its segmenter's factory. Adding a method: its value and name in
// kSegmentationMethodTable, its file <name>_segmenter.cpp with a Segmenter and its factory
// (declared in segmenter.hpp), and its row here.
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "perception/segmenter.hpp"

namespace gw {

struct SegmenterRow {
  SegmentationMethod method;
  std::unique_ptr<Segmenter> (*make)();
};

/// Every row, in the order of kSegmentationMethodTable.
std::span<const SegmenterRow> segmenterRows();
/// The segmenter of `m`: one shared, stateless instance per method, made on first use
/// (thread-safe). ParameterError for a value outside the table.
const Segmenter& segmenterFor(SegmentationMethod m);
/// The segmenter named `name`; ParameterError "segmentation_method = 'x' is not one of {...}".
const Segmenter& segmenterNamed(std::string_view name);
/// "Segmentation method: auto = ...; threshold = ...; ..." from the descriptions, the
/// segmentation_method parameter's help in grasp-cli and the workbench's parameter panel.
std::string segmentationMethodsHelp();

}  // namespace gw
