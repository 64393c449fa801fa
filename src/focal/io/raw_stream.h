#pragma once
// Byte-level helpers shared by the readers: file sizes, plain reads, zlib/gzip streams
// checked without trusting the header, and stored-type → float conversion.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <focal/io/volume_reader.h>
#include <focal/volume/voxel_buffer.h>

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

/// Reads `count` bytes at `offset` into `out` (pread of 4 MiB chunks in parallel, checked).
/// `progress` (optional) hears the fraction read, chunk by chunk, on the calling thread.
void read_bytes(const std::filesystem::path& path, std::uintmax_t offset, std::size_t count, std::byte* out,
                const std::string& source, const ProgressCallback& progress = {});

/// Checks that the gzip or zlib stream starting at `offset` can hold `expected` bytes
/// (ratio bound, before anything is decompressed) and then inflates it through a small
/// buffer: corrupt data or fewer than `expected` bytes is an InputError. When `out` is
/// non-null the first `expected` bytes are stored there.
///
/// With StreamEnd::required the stream must also end (its check value verified) right
/// after those bytes: MetaIO inflates a MetaImage's data until zlib reports the end and
/// loops forever on a stream whose trailer is corrupt (fuzz finding 26).
enum class StreamEnd { optional, required };
void inflate_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location, StreamEnd end = StreamEnd::optional);

/// The same for a bzip2 stream (libbz2; concatenated streams allowed). bzip2 has no useful
/// expansion bound, so only the decompression is capped at `expected`; the caller's memory
/// cap bounds the allocation.
void bunzip2_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location);

/// Converts `count` voxels of `type` (byte order `endian`) to float data units
/// v·slope + intercept.
void convert_to_float(const std::byte* in, VoxelType type, Endian endian, std::size_t count, double slope,
                      double intercept, float* out);

/// Memory reading a frame of `count` voxels of `file_type` takes: the VoxelBuffer, plus a
/// copy in the file's type when that type is converted (wider than 16 bits).
std::size_t voxel_read_bytes(VoxelType file_type, std::size_t count, const std::string& source,
                             const std::string& location);

/// Where to read the file's voxel bytes: straight into `out` when it keeps the file's type
/// (no second copy), else into `scratch`, resized to the file's bytes.
std::byte* voxel_read_target(VoxelBuffer& out, VoxelType file_type, std::vector<std::byte>& scratch);

/// Completes voxels read to `target` (from voxel_read_target): byte order, and the rescale
/// v·slope + intercept — kept as the buffer's mapping when the type is kept, applied when
/// converting to float32.
void finish_voxels(const std::byte* target, VoxelType file_type, Endian endian, double slope, double intercept,
                   VoxelBuffer& out);

/// The byte order of this machine.
Endian native_endian();

} // namespace focal::detail
