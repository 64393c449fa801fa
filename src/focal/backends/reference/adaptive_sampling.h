#pragma once
// Adaptive lens sampling for the reference (docs/design.md §6, after Kang et al. 2020): lens
// samples are spent where a pixel's CoC and its noise need them. Every pixel starts with
// k_first_round progressive samples; after each round the pixels whose estimated noise is
// above the tolerance, or whose visible content has a CoC that k_first_round samples cannot
// cover, and their 3 × 3 neighbours, double their count, up to render.lens_samples.
#include <cstdint>
#include <vector>

#include <focal/backends/reference/lens_tracer.h>

namespace focal::reference {

inline constexpr int k_first_round = 8;
/// A pixel whose visible content has CoC radius ρ (pixels) takes at least ρ²·this samples
/// (the CoC's variance ρ²/4 in px²): its first samples could otherwise all miss a small bright
/// feature that its neighbours show.
inline constexpr double k_samples_per_coc_area = 0.25;

/// The sample counts after which pixels are tested: k_first_round, twice that, … up to
/// `max_samples` (one round of `max_samples` when not adaptive).
std::vector<int> sample_rounds(int max_samples, bool adaptive);

/// The estimated standard error of the pixel's mean, max over R, G, B, α: from the difference
/// of the means of its two halves (for independent samples the difference has variance
/// σ²·(1/n₁ + 1/n₂), the mean σ²/n; for stratified samples the estimate errs high).
float noise_estimate(const PixelSamples& p);

/// Narrows `active` (per pixel, row-major) to the pixels that take the next round: those of
/// this round whose noise estimate is above `tolerance` or whose count is below their CoC's
/// minimum, and their 3 × 3 neighbours still active. Returns how many.
std::int64_t next_round(const LensTracer& tracer, const std::vector<PixelSamples>& pixels, int width, int height,
                        double tolerance, int max_samples, std::vector<std::uint8_t>& active);

} // namespace focal::reference
