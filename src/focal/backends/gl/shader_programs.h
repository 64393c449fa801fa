#pragma once
// The GL backend's shader programs, keyed by their variant and compiled the first time a
// frame needs them: the slice shader's variants (slice.frag: composite, blur-only, separable
// y pass, hardware filtering, occlusion) and the fixed passes (x pass, termination mask, copy,
// combine, gradients, upsample) and the occlusion sweep's variants.
#include <array>
#include <compare>
#include <cstddef>
#include <map>
#include <optional>
#include <string>

#include <focal/backends/gl/shader_program.h>
#include <focal/backends/gl/shader_shared.h>

namespace focal::gl {

/// One variant of slice.frag (its #defines).
struct SliceVariant {
  int composite = FOCAL_COMPOSITE_SOURCE; ///< FOCAL_COMPOSITE_SOURCE, _FRONT or _BACK
  bool blur_only = false;                 ///< filters the buffer and adds no sample (FOCAL_NO_SAMPLE)
  bool separable = false;                 ///< the y pass of a separable filter (FOCAL_SEPARABLE)
  bool hardware_filter = false;           ///< the texture unit's bilinear taps (FOCAL_HARDWARE_FILTER)
  bool occlusion = false;                 ///< directional occlusion: occlusion.frag first (FOCAL_OCCLUSION)
  auto operator<=>(const SliceVariant&) const = default;
};

/// One variant of the occlusion sweep (slice.frag followed by occlusion_sweep.frag).
struct SweepVariant {
  int stage = FOCAL_SWEEP_STORE;      ///< FOCAL_SWEEP_GATHER, _STORE, _SAMPLE, _RAYS, _STORE_RAYS or _APPLY
  int classify = FOCAL_SWEEP_POST_1D; ///< the sample's path (FOCAL_SWEEP_SAMPLE): _POST_1D, _POST_2D, _PREINTEGRATED
  int ray_targets = 1;                ///< rays one pass writes (_RAYS, _APPLY): 1 … FOCAL_MAX_RAY_TARGETS
  auto operator<=>(const SweepVariant&) const = default;
};

/// The programs of the fixed passes.
enum class Pass { blur_x, saturated, copy, combine, gradient, upsample, count };

/// slice.frag's #define lines for `v`.
std::string slice_defines(const SliceVariant& v);
/// The occlusion sweep's #define lines for `v`.
std::string sweep_defines(const SweepVariant& v);

class ShaderPrograms {
public:
  /// The program of slice variant `v`, compiled on first use (the GL context must be current).
  const ShaderProgram& slice(const SliceVariant& v);
  /// The program of pass `p`, compiled on first use.
  const ShaderProgram& pass(Pass p);
  /// The occlusion sweep's program of variant `v`, compiled on first use. It draws into planes
  /// of its own size: the caller sets u_target_size (and u_rect for the whole-plane stages).
  const ShaderProgram& sweep(const SweepVariant& v);
  /// The target size the programs draw into (u_target_size): set in each program when it is
  /// next handed out. The gradient pass sets its own.
  void set_target_size(int width, int height);

private:
  struct Entry {
    ShaderProgram program;
    int width = -1, height = -1; ///< its u_target_size
  };
  const ShaderProgram& sized(Entry& entry) const;

  std::map<SliceVariant, Entry> m_slices;
  std::map<SweepVariant, ShaderProgram> m_sweeps;
  std::array<std::optional<Entry>, static_cast<std::size_t>(Pass::count)> m_passes;
  int m_width = 0, m_height = 0;
};

} // namespace focal::gl
