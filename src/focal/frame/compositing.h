#pragma once
// Constants of front-to-back compositing that every renderer shares (docs/design.md §3).
namespace focal {

/// Opacity at which a ray counts as opaque: later samples are skipped.
inline constexpr float k_early_termination_alpha = 0.99f;

} // namespace focal
