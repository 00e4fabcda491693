// Target generator (alg. 6.2-6.4) and landmark (6.4.1) known answers.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "camera/calibration_io.hpp"
#include "common/error.hpp"
#include "stereo_rig.hpp"
#include "support/test_support.hpp"
#include "target/target_generator.hpp"

namespace gw {
namespace {

using test::idealRig;
using test::landmarkOf;
using test::projectInto;
using test::rectObject;

void expectNear(const cv::Point2d& a, const cv::Point2d& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
}

TEST(Landmark, ThreeDModelOfFig61) {
  const StereoCalibration c = idealRig();
  const LandmarkSegment lm = landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4});
  for (CameraSide s : {CameraSide::Left, CameraSide::Right}) {
    const LandmarkFrame f = landmarkFrame(lm, c, s);
    EXPECT_NEAR(f.length_m, 0.08, 1e-9);
    EXPECT_TRUE(f.V_ln.isApprox(Eigen::Vector3d(1, 0, 0)));
    EXPECT_TRUE(f.V_lnn.isApprox(Eigen::Vector3d(0, -1, 0)));  // away from the bottom border
    EXPECT_NEAR(f.Pc.z(), 0.4, 1e-12);
  }
  EXPECT_NEAR(landmarkFrame(lm, c, CameraSide::Right).Pc.x(), -0.12, 1e-9);
}

TEST(Landmark, SavedInTheCalibrationFileAndReadBack) {
  const StereoCalibration c = idealRig();
  LandmarkSegment lm = landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4});
  lm.border = ImageBorder::Left;
  const std::string path = test::tempDir() + "/calib.json";
  saveCalibrationWithLandmark(c, lm, path);
  EXPECT_NO_THROW(loadCalibration(path));  // the camera reader accepts the section
  const auto back = loadLandmark(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->border, ImageBorder::Left);
  expectNear(back->p_px[1][1], lm.p_px[1][1], 1e-9);
  EXPECT_DOUBLE_EQ(back->depth_m[0], 0.4);
  // Errors name the field.
  nlohmann::json j = landmarkToJson(lm);
  j["depth_m"] = -1;
  try {
    landmarkFromJson(j, "x.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("landmark.depth_m"), std::string::npos) << e.what();
  }
  j = landmarkToJson(lm);
  j["border"] = "diagonal";
  EXPECT_THROW(landmarkFromJson(j, "x.json"), InputError);
  saveCalibration(c, path);
  EXPECT_FALSE(loadLandmark(path).has_value());
}

// Rectangle 6 x 3 cm centred at C, grasped across its 3 cm side at x = C.x - 1 cm:
// base side = the short side at x = C.x - 3 cm, d_ln,g = 2 cm, h_bb = 6 cm,
// w_bb1 = w_bb2 = 1.5 cm. Landmark along +X at y = 8 cm, bottom border: the target
// is the object turned by -90 deg with the base on the landmark line.
TEST(TargetGenerator, KnownAnswer) {
  const StereoCalibration c = idealRig();
  const LandmarkSegment lm = landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4});
  const Eigen::Vector3d C(0.01, -0.02, 0.45);
  TargetInput in;
  in.grasp_valid = in.new_grasp = true;
  const Eigen::Vector3d G1 = C + Eigen::Vector3d(-0.01, -0.015, 0), G2 = C + Eigen::Vector3d(-0.01, 0.015, 0);
  ObjectDescription obj[2];
  for (int cam = 0; cam < 2; ++cam) {
    in.grasp_px[cam] = {projectInto(c, cam, G1), projectInto(c, cam, G2)};
    obj[cam] = rectObject(c, cam, C, 0.06, 0.03);
    in.objects[cam] = &obj[cam];
  }
  const TargetResult r = computeTarget(in, c, lm, TargetParams{});
  ASSERT_EQ(r.status, TargetStatus::Ok) << r.message;
  EXPECT_NEAR(r.d_g12_m, 0.03, 1e-9);
  EXPECT_NEAR(r.d_lng_m, 0.02, 1e-9);
  EXPECT_NEAR(r.h_bb_m, 0.06, 1e-9);
  EXPECT_NEAR(r.w_bb1_m, 0.015, 1e-9);
  EXPECT_NEAR(r.w_bb2_m, 0.015, 1e-9);
  EXPECT_NEAR(r.d_ln12_m, 0.08, 1e-9);
  EXPECT_NEAR(r.alpha_deg, 90, 1e-6);
  EXPECT_EQ(r.side, -1);
  for (int cam = 0; cam < 2; ++cam) {
    SCOPED_TRACE(cam);
    expectNear(r.target_px[cam][0], projectInto(c, cam, {-0.015, 0.06, 0.4}), 1e-6);
    expectNear(r.target_px[cam][1], projectInto(c, cam, {0.015, 0.06, 0.4}), 1e-6);
    expectNear(r.target_box_px[cam][0], projectInto(c, cam, {-0.015, 0.08, 0.4}), 1e-6);
    expectNear(r.target_box_px[cam][1], projectInto(c, cam, {-0.015, 0.02, 0.4}), 1e-6);
    expectNear(r.target_box_px[cam][2], projectInto(c, cam, {0.015, 0.02, 0.4}), 1e-6);
    expectNear(r.target_box_px[cam][3], projectInto(c, cam, {0.015, 0.08, 0.4}), 1e-6);
  }
  // The target is a rotation of the current configuration (not a mirror image):
  // the signed area of (g1, g2, base centre) keeps its sign.
  EXPECT_TRUE(r.size_test_ok);
  EXPECT_TRUE(r.observability_test_ok);
}

TEST(TargetGenerator, Infeasibility) {
  const StereoCalibration c = idealRig();
  const Eigen::Vector3d C(0.0, 0.0, 0.45);
  TargetInput in;
  in.grasp_valid = true;
  const Eigen::Vector3d G1 = C + Eigen::Vector3d(0, -0.015, 0), G2 = C + Eigen::Vector3d(0, 0.015, 0);
  ObjectDescription obj[2];
  for (int cam = 0; cam < 2; ++cam) {
    in.grasp_px[cam] = {projectInto(c, cam, G1), projectInto(c, cam, G2)};
    obj[cam] = rectObject(c, cam, C + Eigen::Vector3d(0.005, 0, 0), 0.06, 0.03);
    in.objects[cam] = &obj[cam];
  }
  {  // landmark shorter than the grasp
    const TargetResult r = computeTarget(in, c, landmarkOf(c, {-0.01, 0.08, 0.4}, {0.01, 0.08, 0.4}), {});
    EXPECT_EQ(r.status, TargetStatus::Infeasible);
    EXPECT_FALSE(r.size_test_ok);
    EXPECT_NE(r.message.find("grasp-size"), std::string::npos) << r.message;
  }
  {  // landmark so low that the box leaves the image
    const TargetResult r = computeTarget(in, c, landmarkOf(c, {-0.04, 0.145, 0.4}, {0.04, 0.145, 0.4}), {});
    EXPECT_TRUE(r.size_test_ok);
    // the box extends up from the landmark: fine; now a landmark at the top border side
    TargetParams p;
    p.observability_margin_px = 200;
    const TargetResult r2 = computeTarget(in, c, landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4}), p);
    EXPECT_EQ(r2.status, TargetStatus::Infeasible);
    EXPECT_FALSE(r2.observability_test_ok);
    EXPECT_NE(r2.message.find("observability"), std::string::npos) << r2.message;
  }
  {  // swapped images -> negative disparity
    TargetInput sw = in;
    std::swap(sw.grasp_px[0], sw.grasp_px[1]);
    const TargetResult r = computeTarget(sw, c, landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4}), {});
    EXPECT_EQ(r.status, TargetStatus::TriangulationFailed) << r.message;
  }
}

TEST(TargetGenerator, RecomputedOnlyForANewGrasp) {
  const StereoCalibration c = idealRig();
  const Eigen::Vector3d C(0.0, 0.0, 0.45);
  TargetInput in;
  in.grasp_valid = true;
  ObjectDescription obj[2];
  for (int cam = 0; cam < 2; ++cam) {
    in.grasp_px[cam] = {projectInto(c, cam, C + Eigen::Vector3d(0, -0.015, 0)),
                        projectInto(c, cam, C + Eigen::Vector3d(0, 0.015, 0))};
    obj[cam] = rectObject(c, cam, C + Eigen::Vector3d(0.005, 0, 0), 0.06, 0.03);
    in.objects[cam] = &obj[cam];
  }
  TargetGenerator gen;
  EXPECT_EQ(gen.update(in, c).status, TargetStatus::NoLandmark);
  gen.setLandmark(landmarkOf(c, {-0.04, 0.08, 0.4}, {0.04, 0.08, 0.4}));
  const TargetResult r1 = gen.update(in, c);
  ASSERT_EQ(r1.status, TargetStatus::Ok) << r1.message;
  EXPECT_TRUE(r1.computed_this_frame);
  TargetInput moved = in;
  for (auto& cam : moved.grasp_px)
    for (auto& p : cam) p += cv::Point2d(10, 5);
  const TargetResult r2 = gen.update(moved, c);
  EXPECT_FALSE(r2.computed_this_frame);
  expectNear(r2.target_px[0][0], r1.target_px[0][0], 0);
  moved.new_grasp = true;
  EXPECT_TRUE(gen.update(moved, c).computed_this_frame);
  in.grasp_valid = false;
  EXPECT_EQ(gen.update(in, c).status, TargetStatus::NoGrasp);
}

}  // namespace
}  // namespace gw
