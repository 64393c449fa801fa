#include <focal/frame/metrics.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal {
namespace {

void check_same_size(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("image comparison",
                     fmt::format("image sizes differ: {}x{} vs {}x{}", a.width, a.height, b.width, b.height));
  if (a.empty()) throw InputError("image comparison", "images are empty");
}

/// Luminance ×10⁴ of 8-bit sRGB RGB, kept integral (Rec. 709 weights 0.2126, 0.7152,
/// 0.0722) so that window sums are exact and SSIM does not depend on summation order.
std::vector<std::int64_t> luminance_e4(const Image8& rgb) {
  std::vector<std::int64_t> y(rgb.data.size() / 3);
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = 2126 * std::int64_t{rgb.data[3 * i]} + 7152 * std::int64_t{rgb.data[3 * i + 1]} +
           722 * std::int64_t{rgb.data[3 * i + 2]};
  return y;
}

/// Sums over one window (or column strip) of x, y, x², y², xy.
struct Moments {
  std::int64_t x = 0, y = 0, xx = 0, yy = 0, xy = 0;
  void add(std::int64_t a, std::int64_t b, std::int64_t sign) {
    x += sign * a, y += sign * b, xx += sign * a * a, yy += sign * b * b, xy += sign * a * b;
  }
  void add(const Moments& m, std::int64_t sign) {
    x += sign * m.x, y += sign * m.y, xx += sign * m.xx, yy += sign * m.yy, xy += sign * m.xy;
  }
};

double window_ssim(const Moments& m, std::int64_t n) {
  constexpr double c1 = (0.01 * 255.0) * (0.01 * 255.0);
  constexpr double c2 = (0.03 * 255.0) * (0.03 * 255.0);
  const double scale = 1e4; // luminance unit
  const double mean_x = static_cast<double>(m.x) / (static_cast<double>(n) * scale);
  const double mean_y = static_cast<double>(m.y) / (static_cast<double>(n) * scale);
  // Exact integer numerators of the sample (co)variances: n·Σxy − Σx·Σy.
  const double denom = static_cast<double>(n > 1 ? n * (n - 1) : 1) * scale * scale;
  const double var_x = static_cast<double>(n * m.xx - m.x * m.x) / denom;
  const double var_y = static_cast<double>(n * m.yy - m.y * m.y) / denom;
  const double cov = static_cast<double>(n * m.xy - m.x * m.y) / denom;
  return ((2.0 * mean_x * mean_y + c1) * (2.0 * cov + c2)) /
         ((mean_x * mean_x + mean_y * mean_y + c1) * (var_x + var_y + c2));
}

} // namespace

double psnr_db(const Image& a, const Image& b) {
  check_same_size(a, b);
  const Image8 qa = to_srgb8_rgb(a), qb = to_srgb8_rgb(b);
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < qa.data.size(); ++i) {
    const std::int64_t d = std::int64_t{qa.data[i]} - std::int64_t{qb.data[i]};
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  const double mse = static_cast<double>(sum) / static_cast<double>(qa.data.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

double ssim(const Image& a, const Image& b) {
  check_same_size(a, b);
  const std::vector<std::int64_t> ya = luminance_e4(to_srgb8_rgb(a)), yb = luminance_e4(to_srgb8_rgb(b));
  const int w = a.width, h = a.height;
  const int win_w = std::min(8, w), win_h = std::min(8, h);
  const std::int64_t n = std::int64_t{win_w} * win_h;
  const auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x; };

  // Column sums over the current band of win_h rows, slid down one row at a time; each band
  // is then swept left to right with a running window sum (stride 1, exact integers).
  std::vector<Moments> columns(static_cast<std::size_t>(w));
  for (int y = 0; y < win_h; ++y)
    for (int x = 0; x < w; ++x) columns[x].add(ya[at(x, y)], yb[at(x, y)], 1);
  double total = 0.0;
  for (int y0 = 0;; ++y0) {
    Moments window;
    for (int x = 0; x < win_w; ++x) window.add(columns[x], 1);
    for (int x0 = 0;; ++x0) {
      total += window_ssim(window, n);
      if (x0 + win_w >= w) break;
      window.add(columns[x0 + win_w], 1);
      window.add(columns[x0], -1);
    }
    if (y0 + win_h >= h) break;
    for (int x = 0; x < w; ++x) {
      columns[x].add(ya[at(x, y0 + win_h)], yb[at(x, y0 + win_h)], 1);
      columns[x].add(ya[at(x, y0)], yb[at(x, y0)], -1);
    }
  }
  const double windows = static_cast<double>(w - win_w + 1) * static_cast<double>(h - win_h + 1);
  return total / windows;
}

ImageMetrics compare_images(const Image& a, const Image& b) { return {psnr_db(a, b), ssim(a, b)}; }

Image difference_image(const Image& a, const Image& b, float scale) {
  check_same_size(a, b);
  const Image8 qa = to_srgb8_rgb(a), qb = to_srgb8_rgb(b);
  Image out(a.width, a.height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int{qa.data[3 * i + c]} - int{qb.data[3 * i + c]});
      const long code = std::clamp(std::lround(static_cast<float>(d) * scale), 0L, 255L);
      out.pixels[i][c] = srgb8_to_linear(static_cast<std::uint8_t>(code));
    }
  return out;
}

} // namespace focal
