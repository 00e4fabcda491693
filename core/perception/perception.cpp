#include "perception/perception.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "common/error.hpp"
#include "common/param_table.hpp"
#include "perception/object_mask.hpp"
#include "perception/segmenter_registry.hpp"
#include "perception/working_resolution.hpp"

namespace gw {

namespace {

/// The rows of SegmentationParams (segmentation.hpp) in the perception group.
std::vector<ParamField<PerceptionParams>> segmentationFields() {
  using F = ParamFields<PerceptionParams>;
  return {
      F::choice(
          "segmentation_method", [](auto& s) -> auto& { return s.segmentation.method; },
          kSegmentationMethodTable, segmentationMethodsHelp()),
      F::real(
          "border_fraction", [](auto& s) -> auto& { return s.segmentation.floor.model.border_fraction; },
          0.005, 0.4, "", "Width of the border strip the floor model is fitted on, fraction of min(w, h)"),
      F::real(
          "floor_smoothing_sigma_px",
          [](auto& s) -> auto& { return s.segmentation.floor.model.smoothing_sigma_px; }, 0.0, 20.0, "px",
          "Floor model: Gaussian smoothing of the colour features (0 = off)"),
      F::integer(
          "texture_radius_px", [](auto& s) -> auto& { return s.segmentation.floor.model.texture_radius_px; },
          1, 20, "px", "Floor model: half side of the texture window (local standard deviation of L*)"),
      F::real(
          "texture_weight", [](auto& s) -> auto& { return s.segmentation.floor.model.texture_weight; }, 0.0,
          10.0, "", "Floor model: weight of the texture difference in the distance D (0 = colour only)"),
      F::real(
          "texture_tolerance", [](auto& s) -> auto& { return s.segmentation.floor.model.texture_tolerance; },
          0.0, 20.0, "sigma", "Floor model: texture within this many floor sigmas counts as floor"),
      F::integer(
          "chroma_radius_px", [](auto& s) -> auto& { return s.segmentation.floor.model.chroma_radius_px; }, 0,
          20, "px", "Floor model: half side of the chroma window (local mean of a*, b*; 0 = per pixel only)"),
      F::real(
          "shadow_min_ratio", [](auto& s) -> auto& { return s.segmentation.floor.model.shadow_min_ratio; },
          0.0, 1.0, "", "Shadow model: darkest shadow, L* / floor L* (darker: an object's dark part)"),
      F::real(
          "object_threshold_sigma",
          [](auto& s) -> auto& { return s.segmentation.floor.cut.object_threshold_sigma; }, 0.5, 50.0,
          "sigma", "Graph cut: distance D from floor or shadow where object and floor are equally likely"),
      F::real(
          "cut_smoothness", [](auto& s) -> auto& { return s.segmentation.floor.cut.smoothness; }, 0.0, 1000.0,
          "", "Graph cut: cost of a label change along a flat edge (contrast-sensitive, as GrabCut's)"),
      F::integer(
          "cut_margin_px", [](auto& s) -> auto& { return s.segmentation.floor.cut.margin_px; }, 1, 200, "px",
          "Graph cut: region around the candidate pixels (D > t / 2) the graph covers"),
      F::real(
          "cut_coarse_resolution_mp",
          [](auto& s) -> auto& { return s.segmentation.floor.cut.coarse_resolution_mp; }, 0.0, 100.0, "MP",
          "Graph cut: solved first on blocks of pixels (about this many megapixels), then at full resolution "
          "in a band around the blocks' outline (0 = one cut at full resolution)"),
      F::integer(
          "join_gap_px", [](auto& s) -> auto& { return s.segmentation.floor.pieces.join_gap_px; }, 0, 200,
          "px", "Object assembly: pieces of the cut's mask at most this far apart are one object (0 = off)"),
      F::choice(
          "object_walls", [](auto& s) -> auto& { return s.walls.mode; }, kObjectWallsModeTable,
          "Walls of a thick object (a wall of the floor's colour): found from the edge of their base and "
          "added to the selected object; auto = on colour images"),
      F::real(
          "walls_min_evidence_ratio", [](auto& s) -> auto& { return s.walls.min_evidence_ratio; }, 1.0,
          1000.0, "", "Walls are added when their base edge is this many times the floor's mean gradient"),
      F::real(
          "walls_max_offset_px", [](auto& s) -> auto& { return s.walls.max_offset_px; }, 6.0, 200.0, "px",
          "Largest offset searched from the top face to its base, px"),
      F::real(
          "walls_max_convergence", [](auto& s) -> auto& { return s.walls.max_convergence; }, 0.0, 0.5, "",
          "Largest height / camera distance (h / Z) searched"),
      F::real(
          "walls_min_sharpness", [](auto& s) -> auto& { return s.walls.min_sharpness; }, 1.0, 100.0, "",
          "Walls are added when their base edge's gradient is this many times its flanks' 3 px away (a "
          "step, not a shadow's penumbra)"),
      F::real(
          "walls_max_edge_on_the_way", [](auto& s) -> auto& { return s.walls.max_edge_on_the_way; }, 0.0,
          10.0, "",
          "A base edge counts when the strongest edge between the top face and it is at most this fraction "
          "of it (a shadow's far edge has the wall's base on the way)"),
      F::choice(
          "border_objects", [](auto& s) -> auto& { return s.segmentation.border_objects; },
          kBorderObjectsTable,
          "Objects touching the image border: ignored when another object does not (auto = with the "
          "border-model methods)"),
  };
}

/// The binarization, extraction and selection rows.
std::vector<ParamField<PerceptionParams>> thesisFields() {
  using F = ParamFields<PerceptionParams>;
  // The reference point is written back as -1 (image centre) when negative.
  auto reference = [](const char* name, double cv::Point2d::*axis, const char* description) {
    auto f = F::real(
        name, [axis](auto& s) -> auto& { return s.reference_px.*axis; }, -1.0, 1e6, "px", description);
    f.get = [axis](const PerceptionParams& s) -> ParamValue {
      return s.reference_px.*axis < 0 ? -1.0 : s.reference_px.*axis;
    };
    return f;
  };
  return {
      F::choice(
          "threshold_method", [](auto& s) -> auto& { return s.binarization.threshold_method; },
          kThresholdMethodTable,
          "Binarization threshold: histogram valley (minimum) method, Otsu, or manual"),
      F::integer(
          "manual_threshold", [](auto& s) -> auto& { return s.binarization.manual_threshold; }, 0, 255,
          "gray", "Gray level of the manual threshold (object/background border)"),
      F::choice(
          "object_polarity", [](auto& s) -> auto& { return s.binarization.polarity; }, kObjectPolarityTable,
          "Object polarity: auto = background is the class dominating the image border"),
      F::real(
          "bimodal_max_valley_ratio",
          [](auto& s) -> auto& { return s.binarization.bimodal_max_valley_ratio; }, 0.0, 1.0, "",
          "Histogram is bimodal if valley <= this fraction of the lower mode"),
      F::integer(
          "histogram_step_px", [](auto& s) -> auto& { return s.binarization.histogram_step_px; }, 1, 16, "px",
          "Histogram counts one pixel every this many in u and v (1 = all)"),
      F::real(
          "smoothing_sigma_px", [](auto& s) -> auto& { return s.extraction.smoothing_sigma_px; }, 0.0, 50.0,
          "px", "Gaussian smoothing of each contour along its length (0 = off)"),
      F::integer(
          "sampling_m", [](auto& s) -> auto& { return s.extraction.sampling_m; }, 1, 100, "",
          "m-sampling: keep one contour point in m as reference point"),
      F::real(
          "min_object_area_px2", [](auto& s) -> auto& { return s.extraction.min_object_area_px2; }, 0.0, 1e9,
          "px2", "Objects with a smaller area (holes subtracted) are ignored"),
      F::real(
          "min_hole_area_px2", [](auto& s) -> auto& { return s.extraction.min_hole_area_px2; }, 0.0, 1e9,
          "px2", "Holes with a smaller area are ignored (0 = keep all)"),
      F::choice("object_selection", &PerceptionParams::selection, kObjectSelectionTable,
                "Object selection: by area, or by centroid distance to the reference point"),
      reference("reference_u_px", &cv::Point2d::x,
                "Reference point u for closest/farthest selection (negative = image centre)"),
      reference("reference_v_px", &cv::Point2d::y,
                "Reference point v for closest/farthest selection (negative = image centre)"),
      F::real(
          "working_resolution_mp", &PerceptionParams::working_resolution_mp, 0.0, 1000.0, "MP",
          "Larger images are perceived reduced to about this many megapixels, contours and grasps mapped "
          "back to full-resolution pixels and the grasp points refined there (0 = always full resolution)"),
  };
}

}  // namespace

const ParamTable<PerceptionParams>& PerceptionParams::table() {
  static const ParamTable<PerceptionParams> t("perception", [] {
    std::vector<ParamField<PerceptionParams>> fields = thesisFields();
    for (auto& f : segmentationFields()) fields.push_back(std::move(f));
    return fields;
  }());
  return t;
}

std::vector<ParamSpec> PerceptionParams::specs() { return table().specs(); }
PerceptionParams PerceptionParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void PerceptionParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

std::vector<char> eligibleObjects(const PerceptionResult& r) {
  std::vector<char> eligible(r.objects.size(), 1);
  bool some_inside = false;
  for (const ObjectDescription& o : r.objects) some_inside = some_inside || !o.external().touches_border;
  if (r.segmentation.ignore_border_objects && some_inside)
    for (std::size_t i = 0; i < r.objects.size(); ++i) eligible[i] = !r.objects[i].external().touches_border;
  return eligible;
}

PerceptionResult perceive(const cv::Mat& image, const PerceptionParams& params) {
  PerceptionResult r;
  perceiveInto(image, params, r);
  return r;
}

namespace {

/// The object selection picks among the eligible ones (-1: none).
int selectedIndex(const PerceptionParams& params, const PerceptionResult& r) {
  const std::vector<char> eligible = eligibleObjects(r);
  return selectObject(r.objects, params.selection, r.reference_px, &eligible);
}

/// Why a threshold mask does not look like a lab scene's ("" when it does):
/// no object at all; the objects (>= min area) hold less than 80% of the
/// object-class pixels (estimated from the sampled histogram): the rest is
/// speckle, i.e. a textured background; or the histogram is not bimodal and
/// the object that would be selected touches the image border (the threshold
/// split an unevenly lit floor, not object from background).
std::string thresholdIncoherence(const PerceptionParams& params, const PerceptionResult& r, int step) {
  const auto& h = r.binarization.histogram;
  double cls = 0;
  const bool bright = r.binarization.polarity == ObjectPolarity::BrightObject;
  for (int g = 0; g < static_cast<int>(h.size()); ++g)
    if ((g > r.binarization.threshold) == bright) cls += h[static_cast<std::size_t>(g)];
  cls *= static_cast<double>(std::max(1, step)) * std::max(1, step);
  if (r.objects.empty()) return "threshold found no object";
  double in_objects = 0;
  for (const ObjectDescription& o : r.objects) in_objects += o.moments.area_px2;
  if (in_objects < 0.8 * cls)
    return "threshold objects hold " + std::to_string(static_cast<int>(100 * in_objects / cls)) +
           "% of the object-class pixels";
  if (!r.binarization.bimodal) {
    const int s = selectedIndex(params, r);
    if (s >= 0 && r.objects[static_cast<std::size_t>(s)].external().touches_border)
      return "histogram not bimodal and the threshold's object touches the image border";
  }
  return "";
}

/// Selection among the eligible objects (border rule), and the competition count.
void selectAmong(const PerceptionParams& params, PerceptionResult& r) {
  const std::vector<char> eligible = eligibleObjects(r);
  r.selected = selectObject(r.objects, params.selection, r.reference_px, &eligible);
  r.competing_objects = 0;
  if (r.selected < 0) return;
  const double a = r.objects[static_cast<std::size_t>(r.selected)].moments.area_px2;
  for (std::size_t i = 0; i < r.objects.size(); ++i)
    if (eligible[i] && static_cast<int>(i) != r.selected && r.objects[i].moments.area_px2 >= 0.5 * a)
      ++r.competing_objects;
}

/// The walls step (object_walls.hpp): searched on the selected object, added when found.
void addWalls(const cv::Mat& image, const PerceptionParams& params, PerceptionResult& r) {
  r.walls = ObjectWallsResult{};
  const ObjectWallsMode mode = params.walls.mode;
  if (mode == ObjectWallsMode::Off || (mode == ObjectWallsMode::Auto && image.channels() != 3)) return;
  const ObjectDescription* o = r.selectedObject();
  if (!o) return;
  cv::Mat1b gray = r.binarization.gray;
  if (gray.empty() || gray.size() != image.size()) gray = convertToGray8(image);
  r.walls = findObjectWalls(gray, r.binarization.mask, *o, params.walls);
  if (!r.walls.applied) return;
  r.walls.added_px = sweepObject(r.binarization.mask, r.walls.roi_px, r.walls);
  r.walls.message += ", " + std::to_string(r.walls.added_px) + " px added";
  r.objects = extractObjects(r.binarization.mask, params.extraction);
  selectAmong(params, r);
}

}  // namespace

namespace {

/// perceiveInto on the image reduced by s (working_resolution.hpp), mapped back.
void perceiveReduced(const cv::Mat& image, const PerceptionParams& params, double s, PerceptionResult& r) {
  cv::Mat reduced;  // fresh: an 8-bit gray result keeps it as its gray image
  reduceByBlocks(image, static_cast<int>(std::lround(1.0 / s)), reduced);
  PerceptionParams wp = workingParams(params, s);
  wp.working_resolution_mp = 0;
  perceiveInto(reduced, wp, r);
  for (ObjectDescription& o : r.objects) mapToFullResolution(o, s, image.size());
  r.reference_px = fullFromWorking(r.reference_px, s);
  r.image_size = image.size();
  r.working_scale = s;
  char buf[120];
  std::snprintf(buf, sizeof buf, "; perceived at %dx%d (working scale %.4f)", reduced.cols, reduced.rows, s);
  r.message += buf;
}

}  // namespace

void perceiveInto(const cv::Mat& image, const PerceptionParams& params, PerceptionResult& r) {
  if (const double s = workingScale(image.size(), params.working_resolution_mp); s < 1) {
    perceiveReduced(image, params, s, r);
    return;
  }
  r.working_scale = 1.0;
  r.image_size = image.empty() ? cv::Size() : image.size();
  r.region = PerceptionRegionUse{};
  r.objects.clear();
  r.selected = -1;
  r.competing_objects = 0;
  r.not_bimodal = false;
  r.reference_px = params.reference_px;
  r.segmentation = segmentImage(image, params.segmentation, params.binarization, r.binarization);
  if (image.empty() || r.binarization.mask.empty()) {
    r.status = PerceptionStatus::EmptyImage;
    r.message = "empty image";
    return;
  }
  bool thresholded = r.segmentation.used == SegmentationMethod::Threshold;
  r.not_bimodal = thresholded && !r.binarization.bimodal;
  std::string bimodal_note = r.not_bimodal ? r.binarization.message : "";
  const cv::Point2d centre((image.cols - 1) * 0.5, (image.rows - 1) * 0.5);
  r.reference_px = {params.reference_px.x < 0 ? centre.x : params.reference_px.x,
                    params.reference_px.y < 0 ? centre.y : params.reference_px.y};
  r.objects = extractObjects(r.binarization.mask, params.extraction);
  if (params.segmentation.method == SegmentationMethod::Auto && thresholded) {
    const std::string why = thresholdIncoherence(params, r, params.binarization.histogram_step_px);
    if (!why.empty()) {  // a textured background: the floor model on the gray image
      SegmentationParams sp = params.segmentation;
      sp.method = SegmentationMethod::FloorModel;
      // The histogram analysis that made auto leave the threshold stays, for the viewers.
      BinarizationResult left = std::move(r.binarization);
      r.segmentation = segmentImage(image, sp, params.binarization, r.binarization);
      r.binarization.smoothed_histogram = std::move(left.smoothed_histogram);
      r.binarization.smoothing_iterations = left.smoothing_iterations;
      r.binarization.bimodal = left.bimodal;
      r.binarization.mode_low = left.mode_low;
      r.binarization.mode_high = left.mode_high;
      r.segmentation.reason = "auto: " + why + " -> floor_model";
      r.objects = extractObjects(r.binarization.mask, params.extraction);
      thresholded = false;  // not_bimodal and its note stay: they describe the image's histogram
    }
  }
  selectAmong(params, r);
  addWalls(image, params, r);
  const std::string how = thresholded ? "threshold " + std::to_string(r.binarization.threshold) + ", "
                                      : r.binarization.method + ", ";
  if (r.selected < 0) {
    r.status = PerceptionStatus::NoObject;
    r.message = "no object of at least " +
                std::to_string(params.extraction.min_object_area_px2).substr(0, 8) + " px2 (" + how +
                toString(r.binarization.polarity) + ")";
  } else {
    r.status = PerceptionStatus::Ok;
    r.message = std::to_string(r.objects.size()) + " object(s), selected #" + std::to_string(r.selected) +
                " (" + toString(params.selection) + ")";
  }
  if (params.segmentation.method == SegmentationMethod::Auto || !thresholded)
    r.message += "; " + r.segmentation.reason;
  if (!thresholded) r.message += "; " + r.binarization.message;
  if (r.walls.searched) r.message += "; " + r.walls.message;
  if (r.competing_objects > 0)
    r.message += "; warning: " + std::to_string(r.competing_objects) +
                 " other object(s) of at least half "
                 "the selected one's area compete";
  if (r.not_bimodal) r.message += "; warning: " + bimodal_note;
}

PrimaryPerceptionFilter::PrimaryPerceptionFilter(std::string name) : Filter(std::move(name)) {
  params_ = ParameterSet(PerceptionParams::specs());
}

std::vector<PortSpec> PrimaryPerceptionFilter::inputs() const {
  return {PortSpec::of(kImage, "gray or colour image"),
          PortSpec::of(kReferencePx, "reference point for closest/farthest selection, px", true)};
}

std::vector<PortSpec> PrimaryPerceptionFilter::outputs() const {
  return {PortSpec::of(kPerception, "objects found and the selected one")};
}

void PrimaryPerceptionFilter::process(Ports& ports) {
  PerceptionParams p = PerceptionParams::fromParameters(params_);
  std::shared_ptr<const cv::Point2d> ref;
  try {
    ref = ports.in(kReferencePx);
  } catch (const WiringError&) {
    ref = nullptr;  // optional input not connected
  }
  if (ref) p.reference_px = *ref;
  auto image = ports.requireIn(kImage);
  // Reuse the buffers of the previous result when no consumer holds it any more.
  const bool in_store =
      last_ && ports.store().get<PerceptionResult>(ports.outputKey(kPerception.str())).get() == last_.get();
  std::shared_ptr<PerceptionResult> out;
  if (in_store && last_.use_count() == 2)  // held only by the store and by us
    out = last_;
  else
    out = std::make_shared<PerceptionResult>();
  perceiveInto(*image, p, *out);
  last_ = out;
  ports.out(kPerception, std::shared_ptr<const PerceptionResult>(out));
}

}  // namespace gw
