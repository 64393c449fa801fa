// PreintegratedTf::integrate against the volume rendering integral of the same segment, taken
// numerically in double: emission and absorption linear in the value between the TF's nodes
// (what the integral functions hold), the value linear from the front to the middle and on to
// the back, the colour attenuated by the segment itself.
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <focal/volume/preintegrated_tf.h>
#include <focal/volume/transfer_function.h>

namespace focal {
namespace {

TfLut ramp_lut() {
  // red and transparent at 0 to blue and nearly opaque at 1: a surface turning opaque inside a
  // segment shows its front (red) more than the extinction-weighted mean (blue) does
  TransferFunction tf;
  tf.tf1d.points = {{0.0, {1, 0, 0, 0}}, {1.0, {0, 0, 1, 0.95f}}};
  return make_tf_lut(tf, 0.0, 1.0, 1.0, 64);
}

float coord_of(const TfLut& lut, double v) {
  return static_cast<float>((v - lut.first_centre()) * lut.value_scale + 0.5);
}

struct Exact {
  glm::dvec3 colour{0.0}; // premultiplied
  double alpha = 0.0;
};

// The integral by the midpoint rule over `steps` pieces: (τ, τ·rgb) linear between nodes.
Exact exact(const PreintegratedTf& p, float cf, float cm, float cb, double ratio, int steps = 200000) {
  const auto node_at = [&](double c) {
    const double x = std::clamp(c - 0.5, 0.0, static_cast<double>(p.value_bins - 1));
    const int i = std::min(static_cast<int>(x), p.value_bins - 2);
    const double t = x - i;
    return glm::dvec4(p.node[i]) * (1.0 - t) + glm::dvec4(p.node[i + 1]) * t;
  };
  Exact e;
  double depth = 0.0;
  const double dt = 1.0 / steps;
  for (int k = 0; k < steps; ++k) {
    const double t = (k + 0.5) * dt;
    const double c = t < 0.5 ? cf + 2.0 * t * (cm - cf) : cm + (2.0 * t - 1.0) * (cb - cm);
    const glm::dvec4 n = node_at(c);
    const double d = n.x * ratio * dt;
    // the piece's own attenuation in closed form: emission τc/τ · (1 − e^−d) after e^−depth
    if (n.x > 0.0) e.colour += std::exp(-depth) * -std::expm1(-d) * glm::dvec3(n.y, n.z, n.w) / n.x;
    depth += d;
  }
  e.alpha = -std::expm1(-depth);
  return e;
}

double distance(glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b); }

TEST(PreintegratedTf, SelfAttenuationInsideASegment) {
  const TfLut ramp = ramp_lut();
  const PreintegratedTf p = make_preintegrated_tf(ramp);
  const float cf = coord_of(ramp, 0.1), cb = coord_of(ramp, 0.9), cm = 0.5f * (cf + cb);
  const double ratio = 3.0; // optical depth ~3.5: the back of the segment is mostly hidden
  const PreintegratedTf::Segment s = p.integrate(cf, cm, cb, 0.0f, static_cast<float>(ratio));
  const Exact e = exact(p, cf, cm, cb, ratio);
  // the opacity is exact for any split
  EXPECT_NEAR(s.alpha, e.alpha, 1e-5);
  const glm::dvec3 got = glm::dvec3(s.colour) * static_cast<double>(s.alpha);
  // one piece: the extinction-weighted mean colour, no attenuation inside the segment
  const PreintegratedTf::Segment one = p.integrate(cf, cf, cb, 0.0f, 1e-6f); // optical depth ~0: the mean
  const glm::dvec3 unattenuated = glm::dvec3(one.colour) * e.alpha;
  const double err = distance(got, e.colour), err_one = distance(unattenuated, e.colour);
  EXPECT_LT(err, 0.03) << "pieces: " << err << ", one piece: " << err_one;
  EXPECT_LT(err, 0.25 * err_one) << "pieces: " << err << ", one piece: " << err_one;
  // the emission is centred in front of where it would be without attenuation (the extinction
  // rises along the segment, so nearer the back then)
  EXPECT_GT(one.centroid, 0.55f);
  EXPECT_LT(s.centroid, one.centroid - 0.05f);
  EXPECT_GT(s.centroid, 0.0f);
}

TEST(PreintegratedTf, MiddleValueMakesAThinFeatureVisible) {
  // both ends transparent (value 0), the middle at 0.9: a feature thinner than a segment
  const TfLut ramp = ramp_lut();
  const PreintegratedTf p = make_preintegrated_tf(ramp);
  const float c0 = coord_of(ramp, 0.0), c9 = coord_of(ramp, 0.9);
  const PreintegratedTf::Segment s = p.integrate(c0, c9, c0, 0.0f, 1.0f);
  const Exact e = exact(p, c0, c9, c0, 1.0);
  EXPECT_GT(e.alpha, 0.3);
  EXPECT_NEAR(s.alpha, e.alpha, 1e-5);
  EXPECT_LT(distance(glm::dvec3(s.colour) * static_cast<double>(s.alpha), e.colour), 0.03);
  // symmetric about the middle: emission centred in front of it (the back half is attenuated)
  EXPECT_LT(s.centroid, 0.5f);
}

TEST(PreintegratedTf, HomogeneousSegmentIsTheClosedForm) {
  const TfLut ramp = ramp_lut();
  const PreintegratedTf p = make_preintegrated_tf(ramp);
  // on a node: the table's τ is linear between nodes, −ln(1 − α) of the TF's linear α is not
  const double v = 32.0 / 63.0;
  const float c = coord_of(ramp, v);
  const float alpha_tf = ramp.lookup(static_cast<float>(v)).a;
  for (const float ratio : {0.25f, 1.0f, 3.0f}) {
    const PreintegratedTf::Segment s = p.integrate(c, c, c, 0.0f, ratio);
    EXPECT_NEAR(s.alpha, 1.0 - std::pow(1.0 - alpha_tf, ratio), 1e-5) << ratio;
    // nearly transparent: the emission is spread evenly; dense: the front hides the back
    if (ratio < 0.5f) EXPECT_NEAR(s.centroid, 0.5f, 0.03f);
    if (ratio > 2.0f) EXPECT_LT(s.centroid, 0.4f);
  }
}

TEST(PreintegratedTf, RowRunsAndVisibleCountsOfABoxTf) {
  // a box over values [0.4, 0.6] and gradients [0, 0.25] of [0, 1]: rows below its gradient edge
  // are one run, those above another (transparent everywhere)
  TransferFunction tf;
  tf.kind = TfKind::two_d;
  tf.tf2d.primitives = {{Tf2DShape::box, {0.5, 0.0}, {0.1, 0.25}, {1, 1, 1, 0.5f}}};
  const PreintegratedTf p = make_preintegrated_tf(make_tf_lut(tf, 0.0, 1.0, 1.0, 64, 16));
  ASSERT_EQ(p.row_start.size(), 16U);
  ASSERT_EQ(p.visible.size(), p.node.size());
  ASSERT_EQ(p.visible_any.size(), 64U);
  const int bins = p.value_bins;
  for (int g = 0; g < p.gradient_bins; ++g) {
    const int start = p.row_start[g];
    EXPECT_EQ(start % bins, 0);
    EXPECT_LE(start, g * bins);
    for (int v = 0; v < bins; ++v) { // the run's first row is this row
      EXPECT_EQ(p.node[start + v], p.node[g * bins + v]);
      EXPECT_EQ(p.prefix[start + v], p.prefix[g * bins + v]);
    }
    if (g > 0 && start == g * bins) EXPECT_NE(p.row_start[g - 1], start);
  }
  EXPECT_EQ(p.row_start[1], 0);               // inside the box's gradient range: one run
  EXPECT_EQ(p.row_start[15], p.row_start[8]); // above it: another
  EXPECT_NE(p.row_start[15], 0);
  // the counts: before (low 16 bits) and up to (high) each node, per row and over all rows
  const auto check = [&](const std::uint32_t* counts, const auto& positive) {
    std::uint32_t before = 0;
    for (int v = 0; v < bins; ++v) {
      EXPECT_EQ(counts[v] & 0xffffU, before);
      before += positive(v) ? 1U : 0U;
      EXPECT_EQ(counts[v] >> 16U, before);
    }
    return before;
  };
  for (int g = 0; g < p.gradient_bins; ++g)
    check(&p.visible[g * bins], [&](int v) { return p.node[g * bins + v].x > 0.0f; });
  EXPECT_EQ(p.visible[15 * bins + bins - 1] >> 16U, 0U); // the transparent rows
  const std::uint32_t any = check(p.visible_any.data(), [&](int v) {
    for (int g = 0; g < p.gradient_bins; ++g)
      if (p.node[g * bins + v].x > 0.0f) return true;
    return false;
  });
  EXPECT_GT(any, 0U);
  EXPECT_LT(any, static_cast<std::uint32_t>(bins));
}

} // namespace
} // namespace focal
