#pragma once
// Image quality figures (docs/design.md §7): images are compared as 8-bit sRGB, quantised exactly
// as the PNG writer does (linear_to_srgb8), after compositing over the background.
#include <focal/core/image.h>

namespace focal {

/// PSNR and SSIM of one pair of images.
struct ImageMetrics {
  double psnr_db = 0.0; ///< +infinity when the 8-bit images are identical
  double ssim = 0.0;    ///< in [-1, 1]; 1 when identical
};

/// Peak signal-to-noise ratio in dB over the R, G and B channels of the 8-bit sRGB images:
/// 10 · log10(255² / MSE); +infinity when MSE = 0. Inputs are finished images (already over
/// their background); any remaining transparency counts as being over black, since the
/// premultiplied colour is used. InputError if the sizes differ.
double psnr_db(const Image& a, const Image& b);

/// Structural similarity (Wang et al. 2004) on luminance Y = 0.2126 R + 0.7152 G + 0.0722 B
/// of the 8-bit sRGB values: the mean over all 8×8 windows at stride 1 (uniform weights,
/// sample (co)variances with 1/(N−1)), C1 = (0.01·255)², C2 = (0.03·255)². An image smaller
/// than 8 pixels along an axis uses one window as wide as the image there. Same inputs and
/// errors as psnr_db.
double ssim(const Image& a, const Image& b);

/// Both figures at once.
ImageMetrics compare_images(const Image& a, const Image& b);

/// Per-channel absolute difference of the 8-bit sRGB images, multiplied by `scale` and
/// clamped to 255, as an opaque image whose PNG holds exactly those 8-bit codes.
Image difference_image(const Image& a, const Image& b, float scale = 8.0f);

} // namespace focal
