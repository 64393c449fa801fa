#pragma once
// Byte-level helpers shared by the readers: file sizes, plain reads, zlib/gzip streams
// checked without trusting the header, and stored-type → float conversion.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <focal/io/volume_reader.h>

namespace focal::detail {

/// The largest expansion deflate can achieve is about 1032:1; a header that claims more
/// decompressed bytes than this allows from the compressed size is lying (or truncated).
inline constexpr std::uintmax_t max_deflate_ratio = 1032;

/// Size of a regular file in bytes; InputError(source, "file not found" / "not a regular file").
std::uintmax_t file_size_checked(const std::filesystem::path& path, const std::string& source,
                                 const std::string& location = {});

/// Throws InputError when the file holds fewer than offset + needed bytes ("truncated").
void require_bytes(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t needed,
                   const std::string& source, const std::string& location);

/// Reads `count` bytes at `offset` into `out` (plain fread, checked).
void read_bytes(const std::filesystem::path& path, std::uintmax_t offset, std::size_t count, std::byte* out,
                const std::string& source);

/// Checks that the gzip or zlib stream starting at `offset` can hold `expected` bytes
/// (ratio bound, before anything is decompressed) and then inflates it through a small
/// buffer: corrupt data or fewer than `expected` bytes is an InputError. When `out` is
/// non-null the first `expected` bytes are stored there.
void inflate_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location);

/// The same for a bzip2 stream (libbz2; concatenated streams allowed). bzip2 has no useful
/// expansion bound, so only the decompression is capped at `expected`; the caller's memory
/// cap bounds the allocation.
void bunzip2_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location);

/// Converts `count` voxels of `type` (byte order `endian`) to float data units
/// v·slope + intercept.
void convert_to_float(const std::byte* in, VoxelType type, Endian endian, std::size_t count, double slope,
                      double intercept, float* out);

/// The byte order of this machine.
Endian native_endian();

} // namespace focal::detail
