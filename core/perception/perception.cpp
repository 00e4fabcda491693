#include "perception/perception.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/param_table.hpp"

namespace gw {

const ParamTable<PerceptionParams>& PerceptionParams::table() {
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
  static const ParamTable<PerceptionParams> t(
      "perception",
      {
          F::choice(
              "threshold_method", [](auto& s) -> auto& { return s.binarization.threshold_method; },
              kThresholdMethodTable,
              "Binarization threshold: histogram valley (minimum) method, Otsu, or manual"),
          F::integer(
              "manual_threshold", [](auto& s) -> auto& { return s.binarization.manual_threshold; }, 0, 255,
              "gray", "Gray level of the manual threshold (object/background border)"),
          F::choice(
              "object_polarity", [](auto& s) -> auto& { return s.binarization.polarity; },
              kObjectPolarityTable,
              "Object polarity: auto = background is the class dominating the image border"),
          F::real(
              "bimodal_max_valley_ratio",
              [](auto& s) -> auto& { return s.binarization.bimodal_max_valley_ratio; }, 0.0, 1.0, "",
              "Histogram is bimodal if valley <= this fraction of the lower mode"),
          F::integer(
              "histogram_step_px", [](auto& s) -> auto& { return s.binarization.histogram_step_px; }, 1, 16,
              "px", "Histogram counts one pixel every this many in u and v (1 = all)"),
          F::real(
              "smoothing_sigma_px", [](auto& s) -> auto& { return s.extraction.smoothing_sigma_px; }, 0.0,
              50.0, "px", "Gaussian smoothing of each contour along its length (0 = off)"),
          F::integer(
              "sampling_m", [](auto& s) -> auto& { return s.extraction.sampling_m; }, 1, 100, "",
              "m-sampling: keep one contour point in m as reference point"),
          F::real(
              "min_object_area_px2", [](auto& s) -> auto& { return s.extraction.min_object_area_px2; }, 0.0,
              1e9, "px2", "Objects with a smaller area (holes subtracted) are ignored"),
          F::real(
              "min_hole_area_px2", [](auto& s) -> auto& { return s.extraction.min_hole_area_px2; }, 0.0, 1e9,
              "px2", "Holes with a smaller area are ignored (0 = keep all)"),
          F::choice("object_selection", &PerceptionParams::selection, kObjectSelectionTable,
                    "Object selection: by area, or by centroid distance to the reference point"),
          reference("reference_u_px", &cv::Point2d::x,
                    "Reference point u for closest/farthest selection (negative = image centre)"),
          reference("reference_v_px", &cv::Point2d::y,
                    "Reference point v for closest/farthest selection (negative = image centre)"),
      });
  return t;
}

std::vector<ParamSpec> PerceptionParams::specs() { return table().specs(); }
PerceptionParams PerceptionParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void PerceptionParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

PerceptionResult perceive(const cv::Mat& image, const PerceptionParams& params) {
  PerceptionResult r;
  perceiveInto(image, params, r);
  return r;
}

void perceiveInto(const cv::Mat& image, const PerceptionParams& params, PerceptionResult& r) {
  r.image_size = image.empty() ? cv::Size() : image.size();
  r.objects.clear();
  r.selected = -1;
  r.not_bimodal = false;
  r.reference_px = params.reference_px;
  binarizeInto(image, params.binarization, r.binarization);
  if (image.empty() || r.binarization.mask.empty()) {
    r.status = PerceptionStatus::EmptyImage;
    r.message = "empty image";
    return;
  }
  r.not_bimodal = !r.binarization.bimodal;
  r.objects = extractObjects(r.binarization.mask, params.extraction);
  const cv::Point2d centre((image.cols - 1) * 0.5, (image.rows - 1) * 0.5);
  r.reference_px = {params.reference_px.x < 0 ? centre.x : params.reference_px.x,
                    params.reference_px.y < 0 ? centre.y : params.reference_px.y};
  r.selected = selectObject(r.objects, params.selection, r.reference_px);
  if (r.selected < 0) {
    r.status = PerceptionStatus::NoObject;
    r.message = "no object of at least " +
                std::to_string(params.extraction.min_object_area_px2).substr(0, 8) + " px2 (threshold " +
                std::to_string(r.binarization.threshold) + ", " + toString(r.binarization.polarity) + ")";
  } else {
    r.status = PerceptionStatus::Ok;
    r.message = std::to_string(r.objects.size()) + " object(s), selected #" + std::to_string(r.selected) +
                " (" + toString(params.selection) + ")";
  }
  if (r.not_bimodal) r.message += "; warning: " + r.binarization.message;
}

PrimaryPerceptionFilter::PrimaryPerceptionFilter(std::string name) : Filter(std::move(name)) {
  params_ = ParameterSet(PerceptionParams::specs());
}

std::vector<PortSpec> PrimaryPerceptionFilter::inputs() const {
  return {
      PortSpec::of<cv::Mat>("image", "gray or colour image"),
      PortSpec::of<cv::Point2d>("reference_px", "reference point for closest/farthest selection, px", true)};
}

std::vector<PortSpec> PrimaryPerceptionFilter::outputs() const {
  return {PortSpec::of<PerceptionResult>("perception", "objects found and the selected one")};
}

void PrimaryPerceptionFilter::process(Ports& ports) {
  PerceptionParams p = PerceptionParams::fromParameters(params_);
  std::shared_ptr<const cv::Point2d> ref;
  try {
    ref = ports.in<cv::Point2d>("reference_px");
  } catch (const WiringError&) {
    ref = nullptr;  // optional input not connected
  }
  if (ref) p.reference_px = *ref;
  auto image = ports.requireIn<cv::Mat>("image");
  // Reuse the buffers of the previous result when no consumer holds it any more.
  const bool in_store =
      last_ && ports.store().get<PerceptionResult>(ports.outputKey("perception")).get() == last_.get();
  std::shared_ptr<PerceptionResult> out;
  if (in_store && last_.use_count() == 2)  // held only by the store and by us
    out = last_;
  else
    out = std::make_shared<PerceptionResult>();
  perceiveInto(*image, p, *out);
  last_ = out;
  ports.out<PerceptionResult>("perception", std::shared_ptr<const PerceptionResult>(out));
}

}  // namespace gw
