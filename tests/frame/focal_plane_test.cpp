// The tilted plane of focus (docs/design.md §4.6): angles, three points, the per-pixel inverse
// depth, and every invalid plane named by its parameter.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/focal_plane.h>

namespace focal {

namespace {
View test_view() {
  Camera c;
  c.eye = {10.0, -400.0, 30.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 0.0, 1.0};
  c.fov_y = 30.0;
  return View::make(c, 160, 120);
}
double tan_deg(double d) { return std::tan(d * std::numbers::pi / 180.0); }
} // namespace

TEST(FocalPlane, UntiltedIsTheFocusDepthOnEveryRay) {
  const View view = test_view();
  DofSettings dof;
  glm::dvec3 focus{5.0, 20.0, -3.0};
  const FocalPlane plane = resolve_focal_plane(dof, view, focus);
  EXPECT_FALSE(plane.tilted());
  EXPECT_NEAR(plane.depth0, view.depth(focus), 1e-9);
  EXPECT_NEAR(plane.depth_along(view.pixel_dir(3.0, 100.0)), view.depth(focus), 1e-9);
}

TEST(FocalPlane, TiltRecedesTowardsTheTopAndTheRight) {
  const View view = test_view();
  DofSettings dof;
  dof.tilt_x = 30.0;
  dof.tilt_y = -20.0;
  glm::dvec3 focus{0.0, 0.0, 0.0};
  const FocalPlane plane = resolve_focal_plane(dof, view, focus);
  EXPECT_DOUBLE_EQ(plane.tan_x, tan_deg(30.0));
  EXPECT_DOUBLE_EQ(plane.tan_y, tan_deg(-20.0));
  // through the focus point
  const glm::dvec3 f = view.to_view(focus);
  EXPECT_NEAR(plane.depth_along(f / -f.z), -f.z, 1e-9);
  // a point one unit up in view space lies tan(30°) deeper, one unit right tan(−20°) deeper
  const glm::dvec3 up = f + glm::dvec3(0.0, 1.0, -tan_deg(30.0));
  EXPECT_NEAR(plane.depth_along(up / -up.z), -up.z, 1e-9);
  const glm::dvec3 right = f + glm::dvec3(1.0, 0.0, tan_deg(20.0));
  EXPECT_NEAR(plane.depth_along(right / -right.z), -right.z, 1e-9);
  EXPECT_LT(plane.depth_along(view.pixel_dir(80.0, 119.0)), plane.depth_along(view.pixel_dir(80.0, 0.0)))
      << "the bottom of the image (view y < 0) focuses nearer";
}

TEST(FocalPlane, ThreePointsLieOnThePlaneAndMoveTheFocusOntoTheAxis) {
  const View view = test_view();
  DofSettings dof;
  dof.focal_plane = std::array<glm::dvec3, 3>{glm::dvec3{-40.0, 0.0, -30.0}, {30.0, 40.0, -20.0}, {0.0, -30.0, 40.0}};
  glm::dvec3 focus{99.0, 99.0, 99.0};
  const FocalPlane plane = resolve_focal_plane(dof, view, focus);
  EXPECT_TRUE(plane.tilted());
  for (const glm::dvec3& p : *dof.focal_plane) {
    const glm::dvec3 v = view.to_view(p);
    EXPECT_NEAR(plane.depth_along(v / -v.z), -v.z, 1e-9 * -v.z);
  }
  const glm::dvec3 f = view.to_view(focus);
  EXPECT_NEAR(f.x, 0.0, 1e-9);
  EXPECT_NEAR(f.y, 0.0, 1e-9);
  EXPECT_NEAR(-f.z, plane.depth0, 1e-9);
}

TEST(FocalPlane, InverseDepthFieldIsExactPerPixel) {
  const View view = test_view();
  DofSettings dof;
  dof.tilt_x = 50.0;
  dof.tilt_y = 10.0;
  glm::dvec3 focus{0.0};
  const FocalPlane plane = resolve_focal_plane(dof, view, focus);
  const InverseDepthField l = inverse_depth_field(plane, view);
  for (const auto& [x, y] : {std::pair{0, 0}, {159, 0}, {0, 119}, {77, 31}})
    EXPECT_NEAR(l.at(x, y), plane.inverse_depth(view.pixel_dir(x, y)), 1e-15);
}

TEST(FocalPlane, ScaledPlaneIsFartherAlongEveryRay) {
  const FocalPlane plane{300.0, 0.4, -0.2};
  const glm::dvec3 dir{0.1, -0.05, -1.0};
  EXPECT_NEAR(plane.scaled(1.05).depth_along(dir), 1.05 * plane.depth_along(dir), 1e-9);
}

struct BadPlane {
  const char* name;
  double tilt_x, tilt_y;
  bool points;
  std::array<glm::dvec3, 3> world;
  const char* parameter;
  const char* message;
};

class FocalPlaneErrors : public ::testing::TestWithParam<BadPlane> {};

TEST_P(FocalPlaneErrors, NameTheParameter) {
  const BadPlane& c = GetParam();
  const View view = test_view();
  DofSettings dof;
  dof.tilt_x = c.tilt_x;
  dof.tilt_y = c.tilt_y;
  if (c.points) dof.focal_plane = c.world;
  glm::dvec3 focus{0.0};
  try {
    resolve_focal_plane(dof, view, focus);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), c.parameter);
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    FocalPlane, FocalPlaneErrors,
    ::testing::Values(
        BadPlane{"Tilt90", 90.0, 0.0, false, {}, "dof.tilt_x", "must be in (-90, 90) degrees, got 90"},
        BadPlane{"TiltNaN", 0.0, NAN, false, {}, "dof.tilt_y", "must be in (-90, 90) degrees"},
        BadPlane{"ThroughTheEye", 89.9, 0.0, false, {}, "dof.tilt_x", "does not meet every pixel's ray"},
        BadPlane{
            "Collinear", 0.0, 0.0, true, {glm::dvec3{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, "dof.focal_plane", "collinear"},
        BadPlane{
            "Repeated", 0.0, 0.0, true, {glm::dvec3{1, 2, 3}, {1, 2, 3}, {0, 5, 0}}, "dof.focal_plane", "collinear"},
        BadPlane{"ContainsTheViewDirection",
                 0.0,
                 0.0,
                 true,
                 {glm::dvec3{0, 0, 0}, {10, -400, 30}, {0, 0, 10}},
                 "dof.focal_plane",
                 "contains the view direction"},
        BadPlane{"BehindTheCamera",
                 0.0,
                 0.0,
                 true,
                 {glm::dvec3{0, -500, 0}, {10, -500, 0}, {0, -500, 10}},
                 "dof.focal_plane",
                 "behind the camera"}),
    [](const auto& info) { return std::string(info.param.name); });

} // namespace focal

namespace focal {

TEST(FocalPlane, BoxSectionLiesOnThePlaneInsideTheBox) {
  Camera c;
  c.eye = {0.0, 0.0, 100.0};
  const View view = View::make(c, 64, 64);
  std::array<glm::dvec3, 8> corners;
  for (int i = 0; i < 8; ++i) corners[i] = {(i & 1) ? 10.0 : -10.0, (i & 2) ? 10.0 : -10.0, (i & 4) ? 10.0 : -10.0};
  const FocalPlane flat{100.0, 0.0, 0.0}; // through the centre, facing the camera: a square
  const std::vector<glm::dvec3> square = plane_box_section(flat, view, corners);
  ASSERT_EQ(square.size(), 4u);
  for (const glm::dvec3& p : square) {
    EXPECT_NEAR(-p.z, 100.0, 1e-9);
    EXPECT_NEAR(std::abs(p.x), 10.0, 1e-9);
    EXPECT_NEAR(std::abs(p.y), 10.0, 1e-9);
  }
  const FocalPlane tilted{100.0, 0.5, 0.2};
  const std::vector<glm::dvec3> section = plane_box_section(tilted, view, corners);
  ASSERT_GE(section.size(), 3u);
  for (const glm::dvec3& p : section) {
    EXPECT_NEAR(-p.z, 100.0 + 0.5 * p.y + 0.2 * p.x, 1e-9);
    const glm::dvec3 w = view.to_world(p);
    for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(w[a]), 10.0 + 1e-9);
  }
  EXPECT_TRUE(plane_box_section({300.0, 0.0, 0.0}, view, corners).empty()) << "a plane behind the box misses it";
}

} // namespace focal
