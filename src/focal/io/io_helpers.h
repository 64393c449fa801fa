#pragma once
// Small helpers the io module shares (internal): a FILE that closes itself, the gzip
// magic, lower case, and the trimming of header text.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace focal::detail {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
/// A C stream closed when it goes out of scope; release() it to check fclose yourself.
using File = std::unique_ptr<std::FILE, FileCloser>;

/// fopen as a File (null when it cannot be opened; errno says why).
inline File open_file(const std::filesystem::path& path, const char* mode = "rb") {
  return File(std::fopen(path.c_str(), mode));
}

/// Whether the file starts with the gzip magic bytes 1f 8b.
inline bool is_gzip(const std::filesystem::path& path) {
  unsigned char magic[2] = {0, 0};
  const File f = open_file(path);
  return f && std::fread(magic, 1, 2, f.get()) == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

/// `s` in lower case (ASCII), for comparing file extensions.
inline std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// `s` without the characters of `blanks` at either end.
inline std::string trim(const std::string& s, std::string_view blanks = " \t\r") {
  const auto a = s.find_first_not_of(blanks);
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(blanks) - a + 1);
}

/// `s` without trailing characters of `blanks` (DICOM pads values with spaces or NULs).
inline std::string trim_end(std::string s, std::string_view blanks) {
  while (!s.empty() && blanks.find(s.back()) != std::string_view::npos) s.pop_back();
  return s;
}

} // namespace focal::detail
