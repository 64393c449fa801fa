#pragma once
// The DICOM element walk (internal to the DICOM reader). GDCM allocates each data
// element's declared length before reading it, so a 100-byte file claiming a 4 GB element
// allocates 4 GB (found by fuzz_dicom, docs/robustness.md); GDCM also asserts on many
// malformed files. The walk goes over the elements (explicit/implicit VR, little/big
// endian, nested sequences and encapsulated fragments), checks every defined length against
// the bytes left in the file and what GDCM would assert on, before GDCM sees the file.
// Deflated data sets are left to GDCM.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <focal/io/io_helpers.h>

namespace focal::detail {

/// What DICOM pads text values with.
inline constexpr std::string_view dicom_padding{"\0 ", 2};

/// What the walk learns about a file's top-level data set: GDCM (through ITK) gets some of
/// these wrong, so focal applies them itself.
struct DicomFacts {
  bool little_endian = true;                ///< the data set's byte order (transfer syntax)
  unsigned bits_allocated = 0;              ///< (0028,0100); 0 when absent
  std::optional<std::string> pixel_spacing; ///< (0028,0030), as stored
};

/// Walks `file` (InputError(source, tag, ...) on anything wrong) and returns its facts.
DicomFacts check_element_lengths(const std::string& file, const std::string& source);

class DicomWalk {
public:
  DicomWalk(const std::string& file, const std::string& source);
  DicomFacts run();

private:
  /// Nesting: the data set, sequences, items and encapsulated pixel data.
  enum class Kind { dataset, sequence, item, fragments };
  struct Frame {
    Kind kind;
    std::uintmax_t end;     ///< UINTMAX_MAX: undefined length, closed by a delimiter
    std::uint32_t last = 0; ///< the last tag seen in it
    // The image pixel module of this data set (the file's, or an icon image's item).
    std::optional<unsigned> bits_allocated, bits_stored, high_bit;
    bool pixel_data = false;
  };
  /// The data element being walked: its header, then its value at `offset`.
  struct Element {
    unsigned group = 0, element = 0;
    std::uint32_t tag_number = 0;
    std::string tag; ///< "(GGGG,EEEE)"
    bool meta = false, le = true, ex = true;
    std::uint32_t length = 0;
    bool sequence = false;
  };
  /// The top-level image's attributes, for the checks after the walk.
  struct Image {
    unsigned rows = 0, columns = 0, samples = 1, bits = 0;
    long frames = 1;
    std::optional<std::uint64_t> pixel_bytes; ///< native (not encapsulated) Pixel Data length
    unsigned bits_stored = 0, pixel_representation = 0;
    bool monochrome1 = false;
    double slope = 1.0, intercept = 0.0;
  };
  enum class Next { element, stop, deflated };
  using Collect = void (DicomWalk::*)();
  struct CollectedTag {
    std::uint32_t tag;
    Collect collect;
  };
  static const CollectedTag k_collected[];

  // dicom_walk.cpp: the file, the element headers, lengths and nesting
  bool read_at(std::uintmax_t offset, unsigned char* out, std::size_t n);
  static unsigned u16(const unsigned char* b, bool little);
  static std::uint32_t u32(const unsigned char* b, bool little);
  void skip_preamble();
  Next walk_element();
  void read_element_header();
  void check_meta_information_end() const;
  void item_or_delimiter();
  void check_order();
  std::uint32_t value_length();
  void check_vr(std::string_view vr) const;
  void check_encapsulation() const;
  void check_value_fits() const;
  void meta_element();
  void samples_per_pixel();
  void pixel_module_element();
  Next transfer_syntax();
  void pop();
  void pop_until(Kind kind);
  void check_trailing_bytes();
  void finish();
  std::string value_string();
  unsigned us();

  // dicom_walk_tags.cpp: the top-level attributes collected, and the checks over them
  void collect_top_level();
  void collect_samples();
  void collect_rows_columns();
  void collect_image_dimensions();
  void collect_recognition_code();
  void collect_bits_allocated();
  void collect_number_of_frames();
  void collect_pixel_data();
  void collect_bits_stored();
  void collect_pixel_representation();
  void collect_rescale();
  void collect_photometric();
  void collect_grid_frame_offsets();
  void collect_pixel_spacing();
  void collect_sop_class();
  void check_pixel_module(const Frame& frame);
  void check_image() const;
  void check_rescale() const;
  void check_rt_dose() const;

  const std::string& file_;
  const std::string& source_;
  File f_;
  std::uintmax_t size_ = 0, offset_ = 0;
  unsigned char b_[12] = {};
  bool explicit_vr_ = true, little_ = true;
  std::vector<Frame> frames_;
  bool dataset_seen_ = false;
  /// File meta group length (0002,0000): where the meta information ends (PS3.10 §7.1);
  /// GDCM switches to the data set's transfer syntax there, so the meta elements must end
  /// exactly at that byte.
  std::optional<std::uintmax_t> meta_end_;
  bool encapsulated_ = false; ///< a compressed transfer syntax: Pixel Data must be fragments
  Element el_;
  DicomFacts facts_;
  // Top-level attributes GDCM combines without checking them (it asserts instead).
  bool number_of_frames_ = false;
  Image image_;
  std::optional<std::size_t> grid_frame_offsets_; ///< values in (3004,000C), when not empty
  std::string sop_class_;                         ///< (0002,0002), else (0008,0016)
};

} // namespace focal::detail
