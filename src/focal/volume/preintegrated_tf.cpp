#include <focal/volume/preintegrated_tf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <focal/core/parallel.h>

namespace focal {

float preint_node_coordinate(float coord, int bins) {
  const float x = coord - 0.5f;
  return x >= 0.0f ? std::min(x, static_cast<float>(bins - 1)) : 0.0f; // NaN → 0, as TfLut
}

PreintegratedTf::Point PreintegratedTf::point(float x, int row) const {
  Point p;
  p.bin = std::min(static_cast<int>(x), value_bins - 2);
  p.t = x - static_cast<float>(p.bin);
  const std::size_t e = static_cast<std::size_t>(row) * value_bins + p.bin;
  p.n0 = node[e], p.n1 = node[e + 1], p.p0 = prefix[e];
  return p;
}

glm::vec4 preint_run_mean(const PreintegratedTf::Point& a, const PreintegratedTf::Point& b) {
  const bool a_first = static_cast<float>(a.bin) + a.t <= static_cast<float>(b.bin) + b.t;
  const PreintegratedTf::Point& l = a_first ? a : b;
  const PreintegratedTf::Point& h = a_first ? b : a;
  const auto at = [](const PreintegratedTf::Point& p, float t) { return p.n0 + t * (p.n1 - p.n0); };
  if (l.bin == h.bin) return at(l, 0.5f * (l.t + h.t));
  // the prefix at the first bin's end: its start plus that bin's trapezoid
  const glm::vec4 whole = h.p0 - (l.p0 + 0.5f * (l.n0 + l.n1));
  const glm::vec4 integral = (1.0f - l.t) * at(l, 0.5f * (1.0f + l.t)) + whole + h.t * at(h, 0.5f * h.t);
  const float run = (static_cast<float>(h.bin) - static_cast<float>(l.bin)) + (h.t - l.t);
  return integral / run;
}

void preint_pieces(float coord_front, float coord_mid, float coord_back, float length_ratio, float at0,
                   PreintegratedTf::Piece* pieces) {
  constexpr int half = k_preint_pieces / 2;
  float x[k_preint_pieces + 1];
  for (int k = 0; k <= half; ++k) {
    const float t = static_cast<float>(k) / static_cast<float>(half);
    x[k] = coord_front + t * (coord_mid - coord_front), x[half + k] = coord_mid + t * (coord_back - coord_mid);
  }
  x[0] = coord_front, x[half] = coord_mid, x[k_preint_pieces] = coord_back;
  const float piece = 1.0f / static_cast<float>(k_preint_pieces);
  for (int k = 0; k < k_preint_pieces; ++k) {
    PreintegratedTf::Piece& p = pieces[k];
    p = PreintegratedTf::Piece{};
    p.coord0 = x[k], p.coord1 = x[k + 1], p.ratio = length_ratio * piece;
    p.at = at0 + (static_cast<float>(k) + 0.5f) * piece * (1.0f - at0);
  }
}

PreintegratedTf::Segment PreintegratedTf::composite(const Piece* pieces, int count) const {
  Segment s;
  glm::vec3 colour(0.0f);
  float transmittance = 1.0f, centroid = 0.0f;
  for (int k = 0; k < count; ++k) {
    const Piece& piece = pieces[k];
    // a 2D TF: the two gradient rows around the piece's, blended entry by entry (the run's
    // mean is linear in the entries)
    int g0 = 0, g1 = 0;
    float tg = 0.0f;
    if (gradient_bins > 1) {
      const float g = preint_node_coordinate(piece.gradient_coord, gradient_bins);
      g0 = std::min(static_cast<int>(g), gradient_bins - 1), g1 = std::min(g0 + 1, gradient_bins - 1);
      tg = g - static_cast<float>(g0);
    }
    Point p[2];
    for (int e = 0; e < 2; ++e) {
      const float x = preint_node_coordinate(e == 0 ? piece.coord0 : piece.coord1, value_bins);
      p[e] = point(x, g0);
      if (gradient_bins > 1) {
        const Point q = point(x, g1);
        p[e].n0 += tg * (q.n0 - p[e].n0), p[e].n1 += tg * (q.n1 - p[e].n1), p[e].p0 += tg * (q.p0 - p[e].p0);
      }
    }
    const glm::vec4 m = preint_run_mean(p[0], p[1]);
    if (!(m.x > 0.0f)) continue;
    const float w = transmittance * -std::expm1(-m.x * piece.ratio); // this piece's share of the opacity
    colour += (w / m.x) * glm::vec3(m.y, m.z, m.w) * piece.diffuse + glm::vec3(w * piece.specular);
    centroid += w * piece.at;
    transmittance -= w;
  }
  s.alpha = 1.0f - transmittance;
  if (!(s.alpha > 0.0f)) return Segment{};
  s.colour = colour / s.alpha;
  s.centroid = centroid / s.alpha;
  return s;
}

PreintegratedTf::Segment PreintegratedTf::integrate(float coord_front, float coord_mid, float coord_back,
                                                    float gradient_coord, float length_ratio) const {
  Piece pieces[k_preint_pieces];
  preint_pieces(coord_front, coord_mid, coord_back, length_ratio, 0.0f, pieces);
  for (Piece& p : pieces) p.gradient_coord = gradient_coord;
  return composite(pieces, k_preint_pieces);
}

namespace {
// The nodes and prefix sums of one gradient row, starting at node `row`: τ = −ln(1 − α_tf),
// the prefix by the trapezoid rule, in double.
void build_row(const TfLut& lut, std::size_t row, PreintegratedTf& p) {
  glm::dvec4 sum(0.0), previous(0.0);
  for (int v = 0; v < lut.value_bins; ++v) {
    const glm::vec4 e = lut.table[row + v];
    const double a = std::clamp(static_cast<double>(e.a), 0.0, 1.0);
    const double tau = a >= 1.0 ? k_opaque_extinction : std::min(-std::log1p(-a), double{k_opaque_extinction});
    const glm::dvec4 here(tau, tau * e.r, tau * e.g, tau * e.b);
    if (v > 0) sum += 0.5 * (previous + here);
    previous = here;
    p.node[row + v] = glm::vec4(here);
    p.prefix[row + v] = glm::vec4(sum);
  }
}
} // namespace

PreintegratedTf make_preintegrated_tf(const TfLut& lut) {
  PreintegratedTf p;
  p.value_bins = lut.value_bins, p.gradient_bins = lut.gradient_bins;
  p.node.resize(lut.table.size());
  p.prefix.resize(lut.table.size());
  // rows are independent (a 2D TF has 256 of 1024 nodes each: ~10 ms on one core)
  parallel_for(lut.gradient_bins, 8, [&](std::int64_t g0, std::int64_t g1) {
    for (std::int64_t g = g0; g < g1; ++g) build_row(lut, static_cast<std::size_t>(g) * lut.value_bins, p);
  });
  p.row_start.resize(static_cast<std::size_t>(lut.gradient_bins));
  const auto bins = static_cast<std::ptrdiff_t>(lut.value_bins);
  for (int g = 0; g < lut.gradient_bins; ++g) {
    const std::ptrdiff_t row = g * bins, previous = g > 0 ? p.row_start[g - 1] : 0;
    const auto same = [&](const std::vector<glm::vec4>& v) {
      return std::memcmp(&v[row], &v[previous], sizeof(glm::vec4) * lut.value_bins) == 0;
    };
    p.row_start[g] = static_cast<std::int32_t>(g > 0 && same(p.node) && same(p.prefix) ? previous : row);
  }
  const auto count = [&](const auto& positive, std::uint32_t* out) {
    std::uint32_t before = 0;
    for (int v = 0; v < lut.value_bins; ++v) {
      const std::uint32_t upto = before + (positive(v) ? 1U : 0U);
      out[v] = before | upto << 16U, before = upto;
    }
  };
  p.visible.resize(p.node.size());
  for (int g = 0; g < lut.gradient_bins; ++g)
    count([&](int v) { return p.node[g * bins + v].x > 0.0f; }, &p.visible[g * bins]);
  p.visible_any.resize(static_cast<std::size_t>(lut.value_bins));
  count(
      [&](int v) {
        for (int g = 0; g < lut.gradient_bins; ++g)
          if (p.node[g * bins + v].x > 0.0f) return true;
        return false;
      },
      p.visible_any.data());
  return p;
}

} // namespace focal
