#include <focal/io/raw_stream.h>

#include <bzlib.h>
#include <zlib.h>

#include <atomic>
#include <bit>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>
#include <thread>

#include <unistd.h>

#include <focal/core/error.h>
#include <focal/core/parallel.h>
#include <focal/io/io_helpers.h>
#include <focal/io/memory_limits.h>

namespace focal::detail {

namespace {

File open_at(const std::filesystem::path& path, std::uintmax_t offset, const std::string& source) {
  File file = open_file(path);
  if (!file) throw InputError(source, "cannot open " + path.string() + ": " + std::strerror(errno));
  if (fseeko(file.get(), static_cast<off_t>(offset), SEEK_SET) != 0)
    throw InputError(source, "cannot seek to byte " + std::to_string(offset) + " of " + path.string());
  return file;
}

template <class T> T byte_swapped(T value) {
  auto bytes = std::bit_cast<std::array<unsigned char, sizeof(T)>>(value);
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  return std::bit_cast<T>(bytes);
}

/// Refills an empty zlib input buffer from `file`; false at the end of the file.
bool refill(z_stream& zs, std::FILE* file, std::vector<unsigned char>& in) {
  if (zs.avail_in > 0) return true;
  zs.avail_in = static_cast<uInt>(std::fread(in.data(), 1, in.size(), file));
  zs.next_in = in.data();
  return zs.avail_in > 0;
}

/// The error for zlib status `status` after `produced` bytes of output.
InputError corrupt_stream(const z_stream& zs, int status, std::uintmax_t produced, const std::string& source,
                          const std::string& location) {
  return {source, location,
          std::string("corrupt compressed data: ") + (zs.msg ? zs.msg : "zlib error " + std::to_string(status)) +
              " after " + std::to_string(produced) + " bytes"};
}

/// Reads the rest of a zlib stream whose `expected` bytes have all been produced: only the
/// end of the deflate data and the check value may follow, no further output.
void finish_stream(z_stream& zs, std::FILE* file, std::vector<unsigned char>& in, std::uintmax_t expected,
                   const std::string& source, const std::string& location) {
  unsigned char extra = 0;
  for (;;) {
    if (!refill(zs, file, in))
      throw InputError(source, location,
                       "truncated compressed data: the stream does not end after its " + std::to_string(expected) +
                           " bytes (no check value)");
    zs.next_out = &extra;
    zs.avail_out = 1;
    const int status = inflate(&zs, Z_NO_FLUSH);
    if (zs.avail_out == 0)
      throw InputError(source, location,
                       "the compressed data holds more than the " + std::to_string(expected) +
                           " bytes the header gives");
    if (status == Z_STREAM_END) return;
    if (status != Z_OK && status != Z_BUF_ERROR) throw corrupt_stream(zs, status, expected, source, location);
  }
}

} // namespace

Endian native_endian() { return std::endian::native == std::endian::big ? Endian::big : Endian::little; }

std::uintmax_t file_size_checked(const std::filesystem::path& path, const std::string& source,
                                 const std::string& location) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(source, location, "data file " + path.string() + " not found");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(source, location, path.string() + " is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(source, location, "cannot read the size of " + path.string() + ": " + ec.message());
  return size;
}

void require_bytes(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t needed,
                   const std::string& source, const std::string& location) {
  const std::uintmax_t size = file_size_checked(path, source, location);
  if (offset > size || size - offset < needed)
    throw InputError(source, location,
                     "truncated data: the header needs " + std::to_string(needed) + " bytes of voxels from byte " +
                         std::to_string(offset) + " but " + path.filename().string() + " has " + std::to_string(size) +
                         " bytes");
}

void read_bytes(const std::filesystem::path& path, std::uintmax_t offset, std::size_t count, std::byte* out,
                const std::string& source, const ProgressCallback& progress) {
  File file = open_at(path, offset, source);
  // chunks in parallel: copying from the page cache into fresh pages is the kernel's work,
  // per thread; progress is heard on the calling thread only (a callback may not be thread-safe)
  const int fd = fileno(file.get());
  constexpr std::size_t k_chunk = std::size_t{4} << 20;
  const std::size_t chunks = (count + k_chunk - 1) / k_chunk;
  std::atomic<std::size_t> done{0};
  std::atomic<bool> failed{false};
  const std::thread::id caller = std::this_thread::get_id();
  parallel_for(static_cast<std::int64_t>(chunks), 1, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t c = c0; c < c1 && !failed.load(std::memory_order_relaxed); ++c) {
      const std::size_t begin = static_cast<std::size_t>(c) * k_chunk, n = std::min(k_chunk, count - begin);
      for (std::size_t got = 0; got < n;) {
        const ssize_t r = pread(fd, out + begin + got, n - got, static_cast<off_t>(offset + begin + got));
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) {
          failed = true;
          return;
        }
        got += static_cast<std::size_t>(r);
      }
      const std::size_t total = done.fetch_add(n) + n;
      if (progress && std::this_thread::get_id() == caller)
        progress(static_cast<double>(total) / static_cast<double>(count));
    }
  });
  if (failed)
    throw InputError(source, "truncated data: could not read " + std::to_string(count) + " bytes from byte " +
                                 std::to_string(offset) + " of " + path.string());
  if (progress) progress(1.0);
}

void inflate_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location, StreamEnd end) {
  const std::uintmax_t size = file_size_checked(path, source, location);
  const std::uintmax_t compressed = offset < size ? size - offset : 0;
  // 1 KiB slack covers the gzip header/trailer of tiny streams.
  if (expected / max_deflate_ratio > compressed + 1024)
    throw InputError(source, location,
                     "the header claims " + format_bytes(expected) + " of voxels but the compressed data has only " +
                         std::to_string(compressed) +
                         " bytes (deflate expands at most ~1032×): truncated or wrong sizes");
  File file = open_at(path, offset, source);
  z_stream zs{};
  // 15 + 32: accept both zlib and gzip headers (NRRD/NIfTI use gzip, MetaImage zlib).
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw InputError(source, location, "zlib initialisation failed");
  std::unique_ptr<z_stream, int (*)(z_stream*)> guard(&zs, inflateEnd);
  std::vector<unsigned char> in(1 << 16), scratch(1 << 16);
  std::uintmax_t produced = 0;
  int status = Z_OK;
  while (produced < expected) {
    if (!refill(zs, file.get(), in)) break; // end of file before the stream ended
    const std::uintmax_t want = std::min<std::uintmax_t>(expected - produced, scratch.size());
    unsigned char* dst = out ? reinterpret_cast<unsigned char*>(out) + produced : scratch.data();
    zs.next_out = dst;
    zs.avail_out = static_cast<uInt>(want);
    status = inflate(&zs, Z_NO_FLUSH);
    produced += want - zs.avail_out;
    if (status == Z_STREAM_END) {
      // Concatenated gzip members are legal (pigz, bgzip): continue with the next one.
      if (produced < expected && (zs.avail_in > 0 || !std::feof(file.get()))) {
        inflateReset(&zs);
        continue;
      }
      break;
    }
    if (status != Z_OK && status != Z_BUF_ERROR) throw corrupt_stream(zs, status, produced, source, location);
  }
  if (produced < expected)
    throw InputError(source, location,
                     "truncated compressed data: the header needs " + std::to_string(expected) +
                         " bytes but the stream ends after " + std::to_string(produced));
  if (end == StreamEnd::required && status != Z_STREAM_END)
    finish_stream(zs, file.get(), in, expected, source, location);
}

void bunzip2_checked(const std::filesystem::path& path, std::uintmax_t offset, std::uintmax_t expected, std::byte* out,
                     const std::string& source, const std::string& location) {
  file_size_checked(path, source, location);
  File file = open_at(path, offset, source);
  bz_stream bs{};
  if (BZ2_bzDecompressInit(&bs, 0, 0) != BZ_OK) throw InputError(source, location, "bzip2 initialisation failed");
  std::unique_ptr<bz_stream, int (*)(bz_stream*)> guard(&bs, BZ2_bzDecompressEnd);
  std::vector<char> in(1 << 16), scratch(1 << 16);
  std::uintmax_t produced = 0;
  while (produced < expected) {
    if (bs.avail_in == 0) {
      bs.avail_in = static_cast<unsigned>(std::fread(in.data(), 1, in.size(), file.get()));
      bs.next_in = in.data();
      if (bs.avail_in == 0) break; // end of file before the stream ended
    }
    const std::uintmax_t want = std::min<std::uintmax_t>(expected - produced, scratch.size());
    bs.next_out = out ? reinterpret_cast<char*>(out) + produced : scratch.data();
    bs.avail_out = static_cast<unsigned>(want);
    const int status = BZ2_bzDecompress(&bs);
    produced += want - bs.avail_out;
    if (status == BZ_STREAM_END) {
      if (produced < expected && (bs.avail_in > 0 || !std::feof(file.get()))) { // concatenated streams
        BZ2_bzDecompressEnd(&bs);
        const unsigned avail = bs.avail_in;
        char* next = bs.next_in;
        bs = bz_stream{};
        if (BZ2_bzDecompressInit(&bs, 0, 0) != BZ_OK) throw InputError(source, location, "bzip2 initialisation failed");
        bs.avail_in = avail;
        bs.next_in = next;
        continue;
      }
      break;
    }
    if (status != BZ_OK)
      throw InputError(source, location,
                       "corrupt bzip2 data (libbz2 error " + std::to_string(status) + ") after " +
                           std::to_string(produced) + " bytes");
  }
  if (produced < expected)
    throw InputError(source, location,
                     "truncated compressed data: the header needs " + std::to_string(expected) +
                         " bytes but the stream ends after " + std::to_string(produced));
}

void convert_to_float(const std::byte* in, VoxelType type, Endian endian, std::size_t count, double slope,
                      double intercept, float* out) {
  const bool swap = endian != native_endian();
  const bool identity = slope == 1.0 && intercept == 0.0;
  visit_voxel_type(type, [&](auto tag) {
    using T = typename decltype(tag)::type;
    for (std::size_t n = 0; n < count; ++n) {
      T value;
      std::memcpy(&value, in + n * sizeof(T), sizeof(T));
      if constexpr (sizeof(T) > 1)
        if (swap) value = byte_swapped(value);
      out[n] =
          identity ? static_cast<float>(value) : static_cast<float>(static_cast<double>(value) * slope + intercept);
    }
  });
}

std::size_t voxel_read_bytes(VoxelType file_type, std::size_t count, const std::string& source,
                             const std::string& location) {
  const VoxelType kept = VoxelBuffer::storage_type(file_type);
  std::size_t bytes = checked_add(checked_mul(count, voxel_size(kept), source, location, "byte count"),
                                  VoxelBuffer::k_padding, source, location, "byte count");
  if (kept != file_type)
    bytes = checked_add(bytes, checked_mul(count, voxel_size(file_type), source, location, "byte count"), source,
                        location, "byte count");
  return bytes;
}

std::byte* voxel_read_target(VoxelBuffer& out, VoxelType file_type, std::vector<std::byte>& scratch) {
  if (out.type() == file_type) return out.bytes();
  scratch.resize(out.size() * voxel_size(file_type));
  return scratch.data();
}

void finish_voxels(const std::byte* target, VoxelType file_type, Endian endian, double slope, double intercept,
                   VoxelBuffer& out) {
  if (target != out.bytes()) {
    convert_to_float(target, file_type, endian, out.size(), slope, intercept, out.data<float>());
    return;
  }
  if (endian != native_endian())
    visit_voxel_type(file_type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      if constexpr (sizeof(T) > 1) {
        T* v = reinterpret_cast<T*>(out.bytes());
        for (std::size_t n = 0; n < out.size(); ++n) v[n] = byte_swapped(v[n]);
      }
    });
  out.set_mapping(static_cast<float>(slope), static_cast<float>(intercept));
}

} // namespace focal::detail
