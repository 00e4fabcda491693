#include <gtest/gtest.h>

#include "common/param_table.hpp"
#include "pipeline/behavior.hpp"
#include "pipeline/contour_representation.hpp"
#include "simulation/stereo_renderer.hpp"

namespace gw {
namespace {

// Every parameter struct of the core: its specs carry its defaults, and writing a
// struct into a set and reading it back gives the same struct (checked on the
// values as the set holds them).
template <class S>
void expectRoundTrip(const S& changed, const char* group) {
  SCOPED_TRACE(group);
  ParameterSet p(S::specs());
  for (const auto& s : p.specs()) EXPECT_EQ(s.group, group) << s.name;
  const ParameterSet defaults = p;
  S::table().toParameters(S{}, p);
  for (const auto& s : p.specs())
    EXPECT_TRUE(p.isDefault(s.name)) << s.name << " default differs from the struct";
  S::table().toParameters(changed, p);
  ParameterSet again(S::specs());
  S::table().toParameters(S::fromParameters(p), again);
  int differing = 0;
  for (const auto& s : p.specs()) {
    EXPECT_EQ(p.value(s.name), again.value(s.name)) << s.name;
    differing += p.value(s.name) != defaults.value(s.name);
  }
  EXPECT_GT(differing, 0) << "the changed struct equals the default one";
}

TEST(ParameterTables, EveryCoreStructRoundTrips) {
  PerceptionParams pp;
  pp.binarization.threshold_method = ThresholdMethod::Manual;
  pp.extraction.sampling_m = 5;
  pp.reference_px = {10, -3};
  expectRoundTrip(pp, "perception");
  GraspParams gp;
  gp.curvature_function = CurvatureFunction::KCosine;
  gp.alpha_deg = 150;
  expectRoundTrip(gp, "grasp");
  TrackingParams tp;
  tp.method = TranslationMethod::Homography;
  tp.tracking_window = 9;
  expectRoundTrip(tp, "tracking");
  TargetParams tg;
  tg.recompute_every_frame = true;
  expectRoundTrip(tg, "target");
  ControlParams cp;
  cp.dof = 6;
  cp.interaction = InteractionAt::Mean;
  expectRoundTrip(cp, "control");
  RobotLimits rl;
  rl.max_angular_radps = 0.25;
  expectRoundTrip(rl, "simulation");
  RenderSettings rs;
  rs.fingers.visible = true;
  rs.seed = 42;
  expectRoundTrip(rs, "simulation");
  PolygonGaParams ga;
  ga.ga.population = 300;
  ga.improvement = GaImprovement::None;
  ga.initial = GaInitialPopulation::Seed;
  expectRoundTrip(ga, "contour");
  BSplineFitParams bs;
  bs.accuracy_px = 1.5;
  bs.k_min = 3;
  expectRoundTrip(bs, "contour");
  BehaviorParams bp;
  bp.tracker = ClosedLoopTracker::MomentsFollow;
  expectRoundTrip(bp, "tracking");
}

TEST(ParameterTables, ValuesKeepTheirUnits) {
  ParameterSet p(RobotLimits::specs());
  RobotLimits rl;
  rl.max_angular_radps = CV_PI / 2;
  rl.toParameters(p);
  EXPECT_NEAR(p.getDouble("sim_max_angular_deg_s"), 90.0, 1e-9);
  ParameterSet c(ControlParams::specs());
  EXPECT_EQ(c.getString("control_dof"), "4");
  c.set("control_dof", std::string("6"));
  EXPECT_EQ(ControlParams::fromParameters(c).dof, 6);
}

}  // namespace
}  // namespace gw
