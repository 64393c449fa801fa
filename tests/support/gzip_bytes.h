#pragma once
// gzip compression of a byte buffer (deflate with a gzip wrapper, windowBits 15 + 16), for
// the reader tests and the fuzz targets that write .gz files. Header-only: the fuzz build
// has no test support library.
#include <zlib.h>

#include <cstddef>
#include <vector>

namespace focal::test {

/// gzip-compressed copy of `size` bytes at `data`.
inline std::vector<unsigned char> gzip(const unsigned char* data, std::size_t size) {
  z_stream zs{};
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::vector<unsigned char> out(deflateBound(&zs, size) + 64);
  zs.next_in = const_cast<unsigned char*>(data);
  zs.avail_in = static_cast<uInt>(size);
  zs.next_out = out.data();
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

inline std::vector<unsigned char> gzip(const std::vector<unsigned char>& bytes) {
  return gzip(bytes.data(), bytes.size());
}

} // namespace focal::test
