#pragma once
// Constants of front-to-back compositing that every renderer shares (docs/design.md §3).
namespace focal {

/// Opacity at which a ray counts as opaque: later samples are skipped. The light they could
/// add is at most 1/1024 of the pixel's light.
inline constexpr float k_early_termination_alpha = 1.0f - 1.0f / 1024.0f;

} // namespace focal
