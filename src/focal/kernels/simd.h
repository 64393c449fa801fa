#pragma once
// The SIMD switch. Kernels are written once against Highway (hwy::HWY_NAMESPACE, compiled
// for every x86 target from SSE4 to AVX-512 and picked at run time for the CPU at hand);
// their descriptor `D` is the batch type, and a one-lane descriptor is the scalar instance.
// The hand-written scalar paths stay as the reference the SIMD kernels are tested against,
// and this switch selects between them at run time (`FOCAL_SIMD=0` in the environment, or
// set_simd_enabled) so benchmarks can time both in one run.
#include <string>

namespace focal {

/// Whether SIMD kernels are used (default: yes, unless FOCAL_SIMD=0 / off / scalar;
/// FOCAL_SIMD=avx2 or sse4 caps the instruction set).
bool simd_enabled();
void set_simd_enabled(bool enabled);

/// The instruction set the SIMD kernels run with on this CPU ("AVX3", "AVX2", "SSE4", ...),
/// or "scalar" when SIMD is disabled.
std::string simd_target();

} // namespace focal
