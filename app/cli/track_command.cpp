// grasp-cli track (SEQUENCE_DIR | SCENE.json): perception + grasp tracking
// (thesis 5.4, algorithm 5.2) along a sequence, with --stereo the external
// grasp tracking to the right images. Prints per frame the grasp points, the
// evaluation, the description coordinates and the tracking status (like the
// thesis tables 5.9-5.13); --json writes one object per frame:
//   {"frame", "status", "message", "searched", "window_entry",
//    "left": graspJson (p1, p2, alpha, beta, gamma, failed_criteria, relative, ...),
//    "right": same (with --stereo), "right_status"}
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <opencv2/core/utils/logger.hpp>
#include <sstream>

#include "command.hpp"
#include "common/error.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "servo_remote.hpp"
#include "track_run.hpp"

namespace gw::cli {
namespace {

std::string graspLine(const Grasp& g) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "p1 (" << g.p1_px.x << ", " << g.p1_px.y << ") p2 (" << g.p2_px.x
    << ", " << g.p2_px.y << ")  C1:" << g.p1_loc.contour << " P1:" << g.p1_loc.point
    << " C2:" << g.p2_loc.contour << " P2:" << g.p2_loc.point << "  alpha " << g.eval.alpha1_deg << "/"
    << g.eval.alpha2_deg << " beta " << g.eval.beta1_deg << "/" << g.eval.beta2_deg << " gamma "
    << g.eval.gamma_px << "  failed " << g.eval.failed_count;
  if (g.eval.failed_count) s << " [" << g.eval.reasons() << "]";
  s << std::setprecision(6) << "  distC " << g.relative.dist_c << " angleWImin " << std::setprecision(2)
    << g.relative.angle_w_imin_deg << " distGP1 " << std::setprecision(6) << g.relative.dist_gp1
    << " distGP2 " << g.relative.dist_gp2;
  return s.str();
}

struct TrackOptions {
  std::vector<std::string> inputs;
  std::string source;      ///< --source: any openSource() spec (e.g. dds:/left/image_raw,/right/image_raw)
  RemoteOptions security;  ///< --keystore, --enclave, --security for a dds: source
  std::string method = "moments", json;
  long frames = -1;
  bool frames_given = false, stereo = false, quiet = false;
  std::unique_ptr<ParameterOptions> params;
};

int runTrack(const TrackOptions& opt) {
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  if (opt.params->listRequested()) {
    opt.params->print(std::cout);
    return 0;
  }
  if (opt.source.empty())
    requirePositionals(opt.inputs, 1, "missing SEQUENCE_DIR or SCENE.json", "one SEQUENCE_DIR or SCENE.json");
  else if (!opt.inputs.empty())
    throw UsageError("give either INPUT or --source, not both");
  const std::string spec = opt.source.empty() ? opt.inputs[0] : opt.source;
  ParameterSet set = trackParameters();
  opt.params->apply(set);
  applyTrackMethod(set, opt.method);
  const long max_frames = opt.frames;
  if (opt.frames_given && max_frames < 1) throw UsageError("--frames expects an integer >= 1");

  const bool dds_source = spec.rfind("dds:", 0) == 0;
  if (!opt.security.keystore.empty()) {  // the dds: source reads ROS 2's variables (dds_security.hpp)
    if (!dds_source) throw UsageError("--keystore applies to a dds: source only");
    setenv("ROS_SECURITY_ENABLE", "true", 1);
    setenv("ROS_SECURITY_KEYSTORE", opt.security.keystore.c_str(), 1);
    setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", opt.security.enclave.c_str(), 1);
    setenv("ROS_SECURITY_STRATEGY", opt.security.security.c_str(), 1);
  }
  const bool quiet = opt.quiet || opt.json == "-";
  std::map<std::string, int> counts;
  const nlohmann::json frames = trackSequence(spec, set, max_frames, opt.stereo, [&](const TrackedFrame& f) {
    const std::string status = f.row["status"];
    ++counts[status];
    if (!quiet) {
      const ImageGrasp& left = f.frame.grasp[0];
      std::cout << "frame " << f.row["frame"].get<long>() << ": " << status
                << (f.row["searched"].get<bool>() ? " (searched)" : "") << "\n  left  "
                << (f.row["left"].is_object() ? graspLine(*left.grasp) : f.row["message"].get<std::string>())
                << "\n";
      if (opt.stereo)
        std::cout << "  right "
                  << (f.row["right"].is_object() ? graspLine(*f.frame.grasp[1].grasp)
                                                 : f.row["right_message"].get<std::string>())
                  << "  [" << f.row["right_status"].get<std::string>() << "]\n";
    }
    return true;
  });
  if (!opt.json.empty()) writeOutput(opt.json, frames.dump(2) + "\n");
  if (!quiet) {
    std::cout << frames.size() << " frames:";
    for (const auto& [k, v] : counts) std::cout << " " << k << " " << v << ";";
    std::cout << "\n";
  }
  return 0;
}

Runner defineTrack(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  app.add_option("INPUT", o->inputs, "a sequence folder (left/, right/) or a simulated scene (SCENE.json)");
  app.add_option(
         "--source", o->source,
         "instead of INPUT, any source (sources/open_source.hpp), e.g. dds:/left/image_raw,/right/image_raw: "
         "a stereo pair from two ROS 2 image topics, stamps paired")
      ->type_name("SOURCE");
  app.add_option("--method", o->method, "translation of the grasp between frames and to the right image")
      ->type_name("moments|bspline|homography-first|homography-previous");
  app.add_flag("--stereo", o->stereo, "also track the grasp to the right images (external tracking)");
  app.add_option("--json", o->json, "write one JSON object per frame to FILE (- for stdout)")
      ->type_name("FILE|-");
  CLI::Option* frames =
      app.add_option("--frames", o->frames, "frames to process (default: the whole sequence, 20 for a scene)")
          ->type_name("N")
          ->check(integerText());
  app.add_flag("--quiet", o->quiet, "no per-frame text");
  addSecurityOptions(app, o->security);
  o->params = std::make_unique<ParameterOptions>(app, trackParameters().specs());
  return [o, frames] {
    o->frames_given = frames->count() > 0;
    return runTrack(*o);
  };
}

const Registration trackCommand{
    "track",
    "grasp tracking along a sequence (thesis 5.4, alg. 5.2), --stereo: external tracking to the right",
    &defineTrack};

}  // namespace
}  // namespace gw::cli
