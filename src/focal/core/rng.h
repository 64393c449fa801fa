#pragma once
// Counter-based random numbers: a value depends only on (seed, pixel, sample), never on
// the thread, so Monte Carlo output is independent of the thread count.
#include <cstdint>

namespace focal {

/// SplitMix64 finaliser: a well-mixed 64-bit hash.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform float in [0,1) from a hash of (seed, a, b, c).
constexpr float hash_to_unit(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  std::uint64_t h = mix64(seed ^ mix64(a ^ mix64(b ^ mix64(c))));
  return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
}

} // namespace focal
