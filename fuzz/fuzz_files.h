#pragma once
// Helpers shared by the fuzz targets: the readers take paths, so every input is written to
// a per-process folder on tmpfs (/dev/shm, else /tmp) and read back from there.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace focal::fuzz {

/// The per-process scratch folder, created on first use.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : "/tmp";
    auto d = base / ("focal-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline void write_bytes(const std::filesystem::path& path, const void* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

/// Writes the input to scratch_dir()/name and returns the path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto path = scratch_dir() / name;
  write_bytes(path, data, size);
  return path.string();
}

/// Memory cap of every fuzzed read (ReadOptions::max_memory); libFuzzer runs with
/// -malloc_limit_mb=256, so a header that gets past the cap shows up as a finding.
inline constexpr std::size_t k_fuzz_max_memory = std::size_t{64} << 20;

} // namespace focal::fuzz
