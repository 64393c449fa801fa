// The pinhole camera (src/focal/camera/camera.h), against closed-form answers: the view frame
// View::make builds, the view <-> world transforms, depth, the pixel rays and their
// projection (pixel (0,0) is the top-left pixel, its centre at (0.5, 0.5)), the field of view
// on square and non-square images, and fit_camera's named views.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <focal/camera/camera.h>

namespace focal {

namespace {

constexpr double k_eps = 1e-12;
constexpr double k_pi = std::numbers::pi;

double degrees(double radians) { return radians * 180.0 / k_pi; }

double angle_between(glm::dvec3 a, glm::dvec3 b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

void expect_near(glm::dvec3 actual, glm::dvec3 expected, double eps, const char* what) {
  EXPECT_NEAR(actual.x, expected.x, eps) << what;
  EXPECT_NEAR(actual.y, expected.y, eps) << what;
  EXPECT_NEAR(actual.z, expected.z, eps) << what;
}

void expect_near(glm::dvec2 actual, glm::dvec2 expected, double eps, const char* what) {
  EXPECT_NEAR(actual.x, expected.x, eps) << what;
  EXPECT_NEAR(actual.y, expected.y, eps) << what;
}

// An oblique camera: no view axis along a world axis.
Camera oblique_camera() {
  Camera c;
  c.eye = {3.0, -2.0, 5.0};
  c.target = {-1.0, 4.0, 0.5};
  c.up = {0.2, 0.1, 1.0}; // not perpendicular to the view direction
  c.fov_y = 40.0;
  return c;
}

std::array<glm::dvec3, 8> box_corners(glm::dvec3 lo, glm::dvec3 hi) {
  std::array<glm::dvec3, 8> c{};
  for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
  return c;
}

} // namespace

TEST(View, DefaultCameraIsTheIdentityFrame) {
  // eye on +z looking at the origin, y up: view space is world space moved by the eye
  const View v = View::make(Camera{}, 10, 10);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.world_to_view_rot[c][r], r == c ? 1.0 : 0.0, k_eps);
  expect_near(v.to_view({0.0, 0.0, 0.0}), {0.0, 0.0, -1.0}, k_eps, "target");
  expect_near(v.to_view({2.0, 3.0, 1.0}), {2.0, 3.0, 0.0}, k_eps, "point beside the eye");
  EXPECT_NEAR(v.depth({0.0, 0.0, 0.0}), 1.0, k_eps);
}

TEST(View, MakeBuildsARightHandedOrthonormalFrame) {
  const Camera c = oblique_camera();
  const View v = View::make(c, 64, 48);
  const glm::dmat3& m = v.world_to_view_rot;
  const glm::dmat3 product = m * glm::transpose(m);
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) EXPECT_NEAR(product[col][r], r == col ? 1.0 : 0.0, 1e-12);
  EXPECT_NEAR(glm::determinant(m), 1.0, 1e-12); // right-handed, no reflection
  // rows: right, up, back; back = -forward
  const glm::dvec3 right = glm::row(m, 0), up = glm::row(m, 1), back = glm::row(m, 2);
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  expect_near(back, -forward, 1e-12, "back row");
  expect_near(glm::cross(right, up), back, 1e-12, "right x up = back");
  // the camera's up vector leans towards the view's up, never to the side
  EXPECT_NEAR(glm::dot(right, c.up), 0.0, 1e-12);
  EXPECT_GT(glm::dot(up, c.up), 0.0);
  EXPECT_EQ(v.eye, c.eye);
  EXPECT_EQ(v.width, 64);
  EXPECT_EQ(v.height, 48);
}

TEST(View, TargetLiesOnTheOpticalAxisAtItsDistance) {
  const Camera c = oblique_camera();
  const View v = View::make(c, 32, 32);
  const double distance = glm::length(c.target - c.eye);
  expect_near(v.to_view(c.target), {0.0, 0.0, -distance}, 1e-12, "target in view space");
  expect_near(v.to_view(c.eye), {0.0, 0.0, 0.0}, 1e-12, "eye in view space");
  EXPECT_NEAR(v.depth(c.target), distance, 1e-12);
  EXPECT_NEAR(v.depth(c.eye), 0.0, 1e-12);
}

TEST(View, DepthIsTheDistanceAlongTheAxisNotFromTheEye) {
  const Camera c = oblique_camera();
  const View v = View::make(c, 32, 32);
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  const glm::dvec3 right = glm::row(v.world_to_view_rot, 0), up = glm::row(v.world_to_view_rot, 1);
  for (const double z : {0.5, 2.0, 7.25}) {
    const glm::dvec3 on_axis = c.eye + z * forward;
    EXPECT_NEAR(v.depth(on_axis), z, 1e-12);
    // a plane perpendicular to the axis has one depth
    EXPECT_NEAR(v.depth(on_axis + 3.0 * right - 1.5 * up), z, 1e-12);
  }
  EXPECT_NEAR(v.depth(c.eye - 2.0 * forward), -2.0, 1e-12) << "behind the eye: negative depth";
}

TEST(View, ToWorldAndToViewAreInverses) {
  const View v = View::make(oblique_camera(), 80, 30);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  for (int i = 0; i < 100; ++i) {
    const glm::dvec3 p{u(rng), u(rng), u(rng)};
    expect_near(v.to_world(v.to_view(p)), p, 1e-10, "world -> view -> world");
    expect_near(v.to_view(v.to_world(p)), p, 1e-10, "view -> world -> view");
  }
  // a rigid motion: distances survive
  const glm::dvec3 a{1.0, 2.0, 3.0}, b{-4.0, 0.5, 9.0};
  EXPECT_NEAR(glm::length(v.to_view(a) - v.to_view(b)), glm::length(a - b), 1e-12);
}

TEST(View, FieldOfViewAndScale) {
  for (const double fov : {10.0, 30.0, 60.0, 90.0, 120.0}) {
    Camera c;
    c.fov_y = fov;
    const int w = 40, h = 30;
    const View v = View::make(c, w, h);
    EXPECT_NEAR(v.tan_half_fov, std::tan(fov * k_pi / 360.0), 1e-12);
    EXPECT_NEAR(v.aspect, 4.0 / 3.0, 1e-15);
    EXPECT_NEAR(v.pixels_per_unit, 15.0 / std::tan(fov * k_pi / 360.0), 1e-9);
    // the rays through the top and bottom edges (pixel coordinates -0.5 and h - 0.5) of the
    // centre column span fov_y; the left and right edges span the horizontal field of view
    const double mid_x = (w - 1) / 2.0, mid_y = (h - 1) / 2.0;
    EXPECT_NEAR(degrees(angle_between(v.pixel_dir(mid_x, -0.5), v.pixel_dir(mid_x, h - 0.5))), fov, 1e-9);
    const double fov_x = 2.0 * std::atan(std::tan(fov * k_pi / 360.0) * w / h);
    EXPECT_NEAR(angle_between(v.pixel_dir(-0.5, mid_y), v.pixel_dir(w - 0.5, mid_y)), fov_x, 1e-9);
  }
}

TEST(View, PixelZeroZeroIsTheTopLeft) {
  // pixel rows go down the image, columns to the right: pixel (0,0) looks up and left
  const View v = View::make(Camera{}, 8, 6);
  const glm::dvec3 top_left = v.pixel_dir(0, 0), bottom_right = v.pixel_dir(7, 5);
  EXPECT_LT(top_left.x, 0.0);
  EXPECT_GT(top_left.y, 0.0);
  EXPECT_GT(bottom_right.x, 0.0);
  EXPECT_LT(bottom_right.y, 0.0);
  // the image's corners (pixel centres are at +0.5) are the frustum's corners
  const double t = v.tan_half_fov, a = v.aspect;
  expect_near(v.pixel_dir(-0.5, -0.5), {-t * a, t, -1.0}, 1e-12, "top-left corner");
  expect_near(v.pixel_dir(7.5, -0.5), {t * a, t, -1.0}, 1e-12, "top-right corner");
  expect_near(v.pixel_dir(-0.5, 5.5), {-t * a, -t, -1.0}, 1e-12, "bottom-left corner");
  expect_near(v.pixel_dir(7.5, 5.5), {t * a, -t, -1.0}, 1e-12, "bottom-right corner");
  // y grows downwards, x to the right, in equal steps
  EXPECT_GT(v.pixel_dir(3, 1).y, v.pixel_dir(3, 2).y);
  EXPECT_LT(v.pixel_dir(1, 3).x, v.pixel_dir(2, 3).x);
}

TEST(View, PixelDirHasUnitDepthAndCentresTheImage) {
  for (const auto& [w, h] : {std::pair{9, 7}, std::pair{10, 4}, std::pair{3, 12}, std::pair{1, 1}}) {
    const View v = View::make(oblique_camera(), w, h);
    EXPECT_EQ(v.pixel_dir(0, 0).z, -1.0);
    EXPECT_EQ(v.pixel_dir(w - 1, h - 1).z, -1.0);
    // the optical axis goes through the image's centre, between pixels on even sizes
    expect_near(v.pixel_dir((w - 1) / 2.0, (h - 1) / 2.0), {0.0, 0.0, -1.0}, 1e-15, "centre");
  }
}

TEST(View, ProjectInvertsPixelDir) {
  for (const auto& [w, h] : {std::pair{64, 64}, std::pair{100, 40}, std::pair{30, 90}}) {
    const View v = View::make(oblique_camera(), w, h);
    for (const double x : {0.0, 3.0, w / 2.0, w - 1.0}) {
      for (const double y : {0.0, 5.0, h / 3.0, h - 1.0}) {
        for (const double z : {0.1, 1.0, 25.0}) {
          // every point on pixel (x,y)'s ray projects onto the pixel's centre
          expect_near(v.project(z * v.pixel_dir(x, y)), {x + 0.5, y + 0.5}, 1e-9, "project(pixel ray)");
        }
      }
    }
  }
}

TEST(View, NonSquareImagesHaveSquarePixels) {
  // a length L across the axis at depth z spans L * pixels_per_unit / z pixels, horizontally
  // and vertically alike, on wide and tall images
  for (const auto& [w, h] : {std::pair{200, 50}, std::pair{50, 200}, std::pair{64, 64}}) {
    const View v = View::make(Camera{}, w, h);
    EXPECT_NEAR(v.aspect, static_cast<double>(w) / h, 1e-15);
    const double z = 4.0, length = 0.3;
    const glm::dvec2 centre = v.project({0.0, 0.0, -z});
    expect_near(centre, {w / 2.0, h / 2.0}, 1e-12, "axis at the image centre");
    const glm::dvec2 across = v.project({length, 0.0, -z}) - centre;
    const glm::dvec2 down = v.project({0.0, -length, -z}) - centre; // view -y is image +y
    EXPECT_NEAR(across.x, length * v.pixels_per_unit / z, 1e-9);
    EXPECT_NEAR(across.y, 0.0, 1e-12);
    EXPECT_NEAR(down.y, length * v.pixels_per_unit / z, 1e-9);
    EXPECT_NEAR(down.x, 0.0, 1e-12);
  }
}

TEST(View, WorldPointsProjectWhereTheyAreSeen) {
  // anterior-like camera: eye on +y looking at the origin, z up, so +z is up in the image
  Camera c;
  c.eye = {0.0, 10.0, 0.0};
  c.target = {0.0, 0.0, 0.0};
  c.up = {0.0, 0.0, 1.0};
  const View v = View::make(c, 50, 50);
  const glm::dvec2 centre = v.project(v.to_view(c.target));
  expect_near(centre, {25.0, 25.0}, 1e-12, "target at the image centre");
  EXPECT_LT(v.project(v.to_view({0.0, 0.0, 1.0})).y, centre.y) << "+z is up: smaller row";
  // looking down -y with z up, the view's right is world -x
  EXPECT_GT(v.project(v.to_view({-1.0, 0.0, 0.0})).x, centre.x) << "-x is right: larger column";
}

TEST(FitCamera, NamedViewsLookFromTheirSide) {
  const auto corners = box_corners({0.0, 0.0, 0.0}, {40.0, 60.0, 20.0});
  const glm::dvec3 centre{20.0, 30.0, 10.0};
  struct Expected {
    NamedView view;
    glm::dvec3 side; // from the centre towards the eye
    glm::dvec3 up;
  };
  const Expected expected[] = {
      {NamedView::anterior, {0, 1, 0}, {0, 0, 1}}, {NamedView::posterior, {0, -1, 0}, {0, 0, 1}},
      {NamedView::left, {-1, 0, 0}, {0, 0, 1}},    {NamedView::right, {1, 0, 0}, {0, 0, 1}},
      {NamedView::superior, {0, 0, 1}, {0, 1, 0}}, {NamedView::inferior, {0, 0, -1}, {0, 1, 0}},
  };
  for (const auto& e : expected) {
    const Camera c = fit_camera(corners, e.view, 30.0, 1.0);
    const char* name = to_string(e.view).data();
    expect_near(c.target, centre, 1e-12, name);
    const glm::dvec3 offset = c.eye - c.target;
    expect_near(glm::normalize(offset), e.side, 1e-12, name);
    EXPECT_EQ(c.up, e.up) << name;
    EXPECT_EQ(c.fov_y, 30.0) << name;
    // every corner in front of the eye
    const View v = View::make(c, 64, 64);
    for (const auto& corner : corners) EXPECT_GT(v.depth(corner), 0.0) << name;
  }
}

TEST(FitCamera, BoxFillsTheImageWithAFivePercentMargin) {
  const auto corners = box_corners({-5.0, 2.0, 10.0}, {35.0, 22.0, 90.0});
  const NamedView views[] = {NamedView::anterior, NamedView::posterior, NamedView::left,
                             NamedView::right,    NamedView::superior,  NamedView::inferior};
  for (const auto& [w, h] : {std::pair{64, 64}, std::pair{200, 50}, std::pair{50, 200}}) {
    for (const double fov : {20.0, 45.0}) {
      for (const NamedView view : views) {
        const Camera c = fit_camera(corners, view, fov, static_cast<double>(w) / h);
        const View v = View::make(c, w, h);
        // the largest |NDC| over the corners, horizontally or vertically: 0.95 exactly, so
        // every corner is inside and the nearest edge is touched
        double widest = 0.0;
        for (const auto& corner : corners) {
          const glm::dvec2 p = v.project(v.to_view(corner));
          const double ndc_x = 2.0 * p.x / w - 1.0, ndc_y = 1.0 - 2.0 * p.y / h;
          EXPECT_LE(std::abs(ndc_x), 0.95 + 1e-9) << to_string(view) << " " << w << "x" << h;
          EXPECT_LE(std::abs(ndc_y), 0.95 + 1e-9) << to_string(view) << " " << w << "x" << h;
          widest = std::max({widest, std::abs(ndc_x), std::abs(ndc_y)});
        }
        EXPECT_NEAR(widest, 0.95, 1e-9) << to_string(view) << " " << w << "x" << h << ", fov " << fov;
      }
    }
  }
}

TEST(FitCamera, AnteriorViewShowsSuperiorUp) {
  // a box elongated along z, seen from the front: its top (superior) face is at the top of
  // the image
  const auto corners = box_corners({0.0, 0.0, 0.0}, {10.0, 10.0, 30.0});
  const Camera c = fit_camera(corners, NamedView::anterior, 30.0, 1.0);
  const View v = View::make(c, 64, 64);
  EXPECT_LT(v.project(v.to_view({5.0, 5.0, 30.0})).y, v.project(v.to_view({5.0, 5.0, 0.0})).y);
}

TEST(NamedViewLabels, RoundTrip) {
  for (const auto& [view, label] : EnumLabels<NamedView>::table) {
    EXPECT_EQ(to_string(view), label);
    EXPECT_EQ(parse_enum<NamedView>(label), view);
  }
  EXPECT_EQ(parse_enum<NamedView>("front"), std::nullopt);
  EXPECT_EQ(enum_choices<NamedView>(), "anterior|posterior|left|right|superior|inferior");
}

} // namespace focal

namespace focal {

TEST(View, HalvedKeepsTheFrustumAtHalfTheResolution) {
  Camera cam;
  cam.eye = {1.0, 2.0, 9.0};
  cam.target = {0.5, -0.3, 0.0};
  for (const auto [w, h] : {std::pair{8, 6}, std::pair{7, 5}, std::pair{512, 512}, std::pair{1, 1}})
    for (const auto [sx, sy] : {std::pair{0.0, 0.0}, std::pair{0.2, -0.1}}) {
      cam.shift_x = sx, cam.shift_y = sy;
      const View fine = View::make(cam, w, h);
      const View coarse = fine.halved();
      EXPECT_EQ(coarse.width, (w + 1) / 2);
      EXPECT_EQ(coarse.height, (h + 1) / 2);
      EXPECT_NEAR(coarse.pixels_per_unit, fine.pixels_per_unit / 2.0, 1e-9 * fine.pixels_per_unit);
      // coarse pixel (i, j) is the fine block (2i … 2i+1, 2j … 2j+1): its centre, fine
      // continuous (2i + 1, 2j + 1), is fine pixel (2i + 0.5, 2j + 0.5) in pixel_dir's terms
      for (int j = 0; j < coarse.height; ++j)
        for (int i = 0; i < coarse.width; ++i) {
          const glm::dvec3 a = coarse.pixel_dir(i, j), b = fine.pixel_dir(2.0 * i + 0.5, 2.0 * j + 0.5);
          EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12) << w << "x" << h << " pixel " << i << "," << j;
          const glm::dvec2 p = coarse.project(a);
          EXPECT_NEAR(p.x, i + 0.5, 1e-9);
          EXPECT_NEAR(p.y, j + 0.5, 1e-9);
        }
      EXPECT_NEAR(glm::length(coarse.optical_centre() - fine.optical_centre() / 2.0), 0.0, 1e-9);
    }
}

} // namespace focal
