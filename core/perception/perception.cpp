#include "perception/perception.hpp"

#include <cmath>

#include "common/error.hpp"

namespace gw {

std::vector<ParamSpec> PerceptionParams::specs() {
  const std::string g = "perception";
  const PerceptionParams d;
  return {
      ParamSpec::choice("threshold_method", "valley", {"valley", "otsu", "manual"},
                        "Binarization threshold: histogram valley (minimum) method, Otsu, or manual", g),
      ParamSpec::integer("manual_threshold", d.binarization.manual_threshold, 0, 255, "gray",
                         "Gray level of the manual threshold (object/background border)", g),
      ParamSpec::choice("object_polarity", "auto", {"auto", "dark_object", "bright_object"},
                        "Object polarity: auto = background is the class dominating the image border", g),
      ParamSpec::real("bimodal_max_valley_ratio", d.binarization.bimodal_max_valley_ratio, 0.0, 1.0, "",
                      "Histogram is bimodal if valley <= this fraction of the lower mode", g),
      ParamSpec::integer("histogram_step_px", d.binarization.histogram_step_px, 1, 16, "px",
                         "Histogram counts one pixel every this many in u and v (1 = all)", g),
      ParamSpec::real("smoothing_sigma_px", d.extraction.smoothing_sigma_px, 0.0, 50.0, "px",
                      "Gaussian smoothing of each contour along its length (0 = off)", g),
      ParamSpec::integer("sampling_m", d.extraction.sampling_m, 1, 100, "",
                         "m-sampling: keep one contour point in m as reference point", g),
      ParamSpec::real("min_object_area_px2", d.extraction.min_object_area_px2, 0.0, 1e9, "px2",
                      "Objects with a smaller area (holes subtracted) are ignored", g),
      ParamSpec::real("min_hole_area_px2", d.extraction.min_hole_area_px2, 0.0, 1e9, "px2",
                      "Holes with a smaller area are ignored (0 = keep all)", g),
      ParamSpec::choice("object_selection", "largest", {"largest", "smallest", "closest", "farthest"},
                        "Object selection: by area, or by centroid distance to the reference point", g),
      ParamSpec::real("reference_u_px", -1.0, -1.0, 1e6, "px",
                      "Reference point u for closest/farthest selection (negative = image centre)", g),
      ParamSpec::real("reference_v_px", -1.0, -1.0, 1e6, "px",
                      "Reference point v for closest/farthest selection (negative = image centre)", g),
  };
}

PerceptionParams PerceptionParams::fromParameters(const ParameterSet& p) {
  PerceptionParams r;
  if (p.has("threshold_method"))
    r.binarization.threshold_method = thresholdMethodFromString(p.getString("threshold_method"));
  if (p.has("manual_threshold"))
    r.binarization.manual_threshold = static_cast<int>(p.getInt("manual_threshold"));
  if (p.has("object_polarity"))
    r.binarization.polarity = objectPolarityFromString(p.getString("object_polarity"));
  if (p.has("bimodal_max_valley_ratio"))
    r.binarization.bimodal_max_valley_ratio = p.getDouble("bimodal_max_valley_ratio");
  if (p.has("histogram_step_px"))
    r.binarization.histogram_step_px = static_cast<int>(p.getInt("histogram_step_px"));
  if (p.has("smoothing_sigma_px")) r.extraction.smoothing_sigma_px = p.getDouble("smoothing_sigma_px");
  if (p.has("sampling_m")) r.extraction.sampling_m = static_cast<int>(p.getInt("sampling_m"));
  if (p.has("min_object_area_px2")) r.extraction.min_object_area_px2 = p.getDouble("min_object_area_px2");
  if (p.has("min_hole_area_px2")) r.extraction.min_hole_area_px2 = p.getDouble("min_hole_area_px2");
  if (p.has("object_selection")) r.selection = objectSelectionFromString(p.getString("object_selection"));
  if (p.has("reference_u_px")) r.reference_px.x = p.getDouble("reference_u_px");
  if (p.has("reference_v_px")) r.reference_px.y = p.getDouble("reference_v_px");
  return r;
}

void PerceptionParams::toParameters(ParameterSet& p) const {
  p.set("threshold_method", toString(binarization.threshold_method));
  p.set("manual_threshold", static_cast<std::int64_t>(binarization.manual_threshold));
  p.set("object_polarity", toString(binarization.polarity));
  p.set("bimodal_max_valley_ratio", binarization.bimodal_max_valley_ratio);
  p.set("histogram_step_px", static_cast<std::int64_t>(binarization.histogram_step_px));
  p.set("smoothing_sigma_px", extraction.smoothing_sigma_px);
  p.set("sampling_m", static_cast<std::int64_t>(extraction.sampling_m));
  p.set("min_object_area_px2", extraction.min_object_area_px2);
  p.set("min_hole_area_px2", extraction.min_hole_area_px2);
  p.set("object_selection", toString(selection));
  p.set("reference_u_px", reference_px.x < 0 ? -1.0 : reference_px.x);
  p.set("reference_v_px", reference_px.y < 0 ? -1.0 : reference_px.y);
}

std::string toString(PerceptionStatus s) {
  switch (s) {
    case PerceptionStatus::Ok:
      return "ok";
    case PerceptionStatus::NoObject:
      return "no_object";
    case PerceptionStatus::EmptyImage:
      return "empty_image";
  }
  return "ok";
}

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
