// The DICOM element walk: the file, the element headers, their lengths and the nesting of
// sequences, items and fragments (dicom_walk_tags.cpp: the attributes it collects).
#include <focal/io/dicom_walk.h>

#include <cctype>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

#include <focal/core/error.h>
#include <focal/io/dicom_vr.h>
#include <focal/io/raw_stream.h>

namespace focal::detail {

namespace {

constexpr std::uint32_t undefined = 0xFFFFFFFFu;
constexpr std::uintmax_t open_end = UINTMAX_MAX;

} // namespace

DicomFacts check_element_lengths(const std::string& file, const std::string& source) {
  return DicomWalk(file, source).run();
}

DicomWalk::DicomWalk(const std::string& file, const std::string& source)
    : file_(file), source_(source), f_(open_file(file)) {
  if (!f_) throw InputError(source, "cannot open " + file);
  size_ = file_size_checked(file, source);
}

bool DicomWalk::read_at(std::uintmax_t offset, unsigned char* out, std::size_t n) {
  return fseeko(f_.get(), static_cast<off_t>(offset), SEEK_SET) == 0 && std::fread(out, 1, n, f_.get()) == n;
}

unsigned DicomWalk::u16(const unsigned char* b, bool little) {
  return static_cast<unsigned>(little ? b[0] | b[1] << 8 : b[1] | b[0] << 8);
}

std::uint32_t DicomWalk::u32(const unsigned char* b, bool little) {
  return little
             ? std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24
             : std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[0]} << 24;
}

DicomFacts DicomWalk::run() {
  skip_preamble();
  frames_.push_back({Kind::dataset, size_});
  while (offset_ + 8 <= size_ && read_at(offset_, b_, 8)) {
    const Next next = walk_element();
    if (next == Next::stop) break;
    if (next == Next::deflated) return facts_;
  }
  finish();
  facts_.little_endian = little_;
  return facts_;
}

/// The 128-byte preamble and "DICM", when the file has them. Without a preamble: explicit
/// VR when the first VR field holds two capitals.
void DicomWalk::skip_preamble() {
  if (size_ >= 132 && read_at(128, b_, 4) && std::memcmp(b_, "DICM", 4) == 0) offset_ = 132;
  explicit_vr_ = read_at(offset_, b_, 6) && std::isupper(b_[4]) && std::isupper(b_[5]);
}

/// One data element whose 8 header bytes are in b_.
DicomWalk::Next DicomWalk::walk_element() {
  while (frames_.size() > 1 && offset_ >= frames_.back().end) pop();
  read_element_header();
  check_meta_information_end();
  offset_ += 8;
  if (el_.group == 0xFFFE) {
    item_or_delimiter();
    return Next::element;
  }
  dataset_seen_ = dataset_seen_ || !el_.meta;
  check_order();
  el_.length = value_length();
  check_encapsulation();
  if (el_.length == undefined) { // implicit VR: only sequences have undefined length
    frames_.push_back({el_.ex && !el_.sequence ? Kind::fragments : Kind::sequence, open_end});
    return Next::element;
  }
  check_value_fits();
  if (el_.meta && frames_.size() == 1) meta_element();
  if (el_.group == 0x0028 && el_.element == 0x0002) samples_per_pixel();
  pixel_module_element();
  if (frames_.size() == 1) collect_top_level(); // the file's own data set
  if (el_.meta && el_.element == 0x0010)
    if (const Next next = transfer_syntax(); next != Next::element) return next;
  if (el_.sequence)
    frames_.push_back({Kind::sequence, offset_ + el_.length}); // a defined-length sequence: walk into its items
  else
    offset_ += el_.length;
  return Next::element;
}

void DicomWalk::read_element_header() {
  el_ = Element{};
  el_.meta = u16(b_, true) == 0x0002; // group 0002 is always explicit VR little endian
  el_.le = el_.meta || little_;
  el_.ex = el_.meta || explicit_vr_;
  el_.group = u16(b_, el_.le);
  el_.element = u16(b_ + 2, el_.le);
  el_.tag_number = std::uint32_t{el_.group} << 16 | el_.element;
  el_.tag = fmt::format("({:04X},{:04X})", el_.group, el_.element);
}

void DicomWalk::check_meta_information_end() const {
  if (!el_.meta && !dataset_seen_ && meta_end_ && offset_ != *meta_end_)
    throw InputError(source_, "(0002,0000)",
                     fmt::format("the file meta information ends at byte {} but its group length says {} in {}",
                                 offset_, *meta_end_, file_));
}

/// Items and delimiters: a 4-byte length, no VR. Only items inside sequences / fragment
/// lists and their delimiters (PS3.5 §7.5); GDCM asserts on any other (FFFE,xxxx) tag.
void DicomWalk::item_or_delimiter() {
  const std::uint32_t length = u32(b_ + 4, el_.le);
  const Kind inside = frames_.back().kind;
  const bool nested = frames_.size() > 1;
  const unsigned element = el_.element;
  if (element != 0xE000 && element != 0xE00D && element != 0xE0DD)
    throw InputError(source_, el_.tag, fmt::format("not an item or delimiter tag in {}", file_));
  if (element == 0xE000 && inside != Kind::sequence && inside != Kind::fragments)
    throw InputError(source_, el_.tag, fmt::format("item outside a sequence in {}", file_));
  if (element != 0xE000 && !nested)
    throw InputError(source_, el_.tag, fmt::format("delimiter outside a sequence in {}", file_));
  if (element == 0xE00D) pop_until(Kind::item);
  if (element == 0xE0DD) pop_until(Kind::sequence);
  if (element != 0xE000) return;
  if (length != undefined && length > size_ - offset_)
    throw InputError(source_, el_.tag,
                     fmt::format("item claims {} bytes but {} has only {} left", length, file_, size_ - offset_));
  if (frames_.back().kind == Kind::fragments)
    offset_ += length == undefined ? 0 : length; // a fragment: raw bytes
  else
    frames_.push_back({Kind::item, length == undefined ? open_end : offset_ + length}); // a data set: walk in
}

/// Tags ascend within a data set (PS3.5 §7.1); GDCM asserts on some that do not.
void DicomWalk::check_order() {
  Frame& current = frames_.back();
  if (el_.tag_number <= current.last && current.last != 0)
    throw InputError(source_, el_.tag, fmt::format("data elements out of order in {}", file_));
  current.last = el_.tag_number;
  if (el_.tag_number == 0x7FE00010 && (current.kind == Kind::dataset || current.kind == Kind::item))
    current.pixel_data = true;
}

/// The value length: after an explicit VR (2 bytes, or 4 after two reserved ones), else the
/// 4 bytes after the tag. Sets el_.sequence for an explicit SQ.
std::uint32_t DicomWalk::value_length() {
  if (!el_.ex) return u32(b_ + 4, el_.le);
  const std::string_view vr(reinterpret_cast<const char*>(b_) + 4, 2);
  check_vr(vr);
  el_.sequence = vr == "SQ";
  const bool long_form = is_long_vr(vr);
  // A VR outside the standard's list is corrupt: GDCM would re-read the element as
  // implicit VR (its fallback for broken files), where lengths come from other bytes.
  if (!long_form && !is_short_vr(vr))
    throw InputError(source_, el_.tag, fmt::format("invalid value representation in {}", file_));
  if (!long_form) return u16(b_ + 6, el_.le);
  if (offset_ + 4 > size_ || !read_at(offset_, b_ + 8, 4))
    throw InputError(source_, el_.tag, fmt::format("{} ends inside the header of this data element", file_));
  offset_ += 4;
  return u32(b_ + 8, el_.le);
}

/// GDCM reads the image attributes with gdcm::Attribute, which asserts that the element's VR
/// is the dictionary's (found by fuzz_dicom: (0028,0006) as CS); UN (unknown, as pydicom's
/// rtdose_rle.dcm stores SliceThickness) is compatible with any.
void DicomWalk::check_vr(std::string_view vr) const {
  if (const std::string_view expected = image_attribute_vr(el_.tag_number);
      !expected.empty() && vr != "UN" && expected.find(vr) == std::string_view::npos)
    throw InputError(source_, el_.tag, fmt::format("value representation {} (expected {}) in {}", vr, expected, file_));
  if (const std::string dict_vr =
          dictionary_vr_mismatch(static_cast<std::uint16_t>(el_.group), static_cast<std::uint16_t>(el_.element), vr);
      !dict_vr.empty())
    throw InputError(source_, el_.tag,
                     fmt::format("value representation {} (the DICOM dictionary gives {}) in {}", vr, dict_vr, file_));
}

/// PS3.5 A.4: a compressed transfer syntax encapsulates Pixel Data (undefined length,
/// fragments). GDCM's ImageChangeTransferSyntax fails on native pixels under an RLE syntax
/// and leaks its codec (found by fuzz_dicom, leak-7fbe96b2).
void DicomWalk::check_encapsulation() const {
  if (el_.tag_number == 0x7FE00010 && frames_.size() == 1 && encapsulated_ && el_.length != undefined)
    throw InputError(source_, el_.tag,
                     fmt::format("Pixel Data is not encapsulated (a defined length of {} bytes) but the transfer "
                                 "syntax is a compressed one in {}",
                                 el_.length, file_));
}

void DicomWalk::check_value_fits() const {
  if (el_.length > size_ - offset_)
    throw InputError(
        source_, el_.tag,
        fmt::format("data element claims {} bytes but {} has only {} left", el_.length, file_, size_ - offset_));
}

/// The file meta group length, and every meta element within the length it gives.
void DicomWalk::meta_element() {
  if (el_.element == 0x0000) {
    if (!el_.ex || std::string_view(reinterpret_cast<const char*>(b_) + 4, 2) != "UL" || el_.length != 4 ||
        !read_at(offset_, b_ + 8, 4))
      throw InputError(source_, el_.tag, fmt::format("file meta group length is not a 4-byte UL in {}", file_));
    const std::uint32_t group_length = u32(b_ + 8, true);
    if (group_length > size_ - offset_ - 4)
      throw InputError(source_, el_.tag,
                       fmt::format("file meta group length {} but {} has only {} bytes after it", group_length, file_,
                                   size_ - offset_ - 4));
    meta_end_ = offset_ + 4 + group_length;
  } else if (meta_end_ && offset_ + el_.length > *meta_end_) {
    throw InputError(source_, el_.tag,
                     fmt::format("file meta element ends at byte {}, past the end of the file meta information "
                                 "at byte {} given by (0002,0000) in {}",
                                 offset_ + el_.length, *meta_end_, file_));
  }
}

/// SamplesPerPixel, in any (icon) image: GDCM's PixelFormat::SetSamplesPerPixel asserts
/// spp <= 4 (found by fuzz_dicom).
void DicomWalk::samples_per_pixel() {
  if (el_.length != 2 || !read_at(offset_, b_ + 8, 2))
    throw InputError(source_, el_.tag, fmt::format("SamplesPerPixel is not a 2-byte US in {}", file_));
  const unsigned samples = u16(b_ + 8, el_.le);
  if (samples != 1 && samples != 3 && samples != 4)
    throw InputError(source_, el_.tag, fmt::format("SamplesPerPixel {} (expected 1, 3 or 4) in {}", samples, file_));
}

/// BitsAllocated, BitsStored and HighBit of the data set or item being walked.
void DicomWalk::pixel_module_element() {
  Frame& current = frames_.back();
  if (el_.group != 0x0028 || (el_.element != 0x0100 && el_.element != 0x0101 && el_.element != 0x0102) ||
      current.kind == Kind::sequence || current.kind == Kind::fragments)
    return;
  static constexpr const char* names[] = {"BitsAllocated", "BitsStored", "HighBit"};
  if (el_.length != 2 || !read_at(offset_, b_ + 8, 2))
    throw InputError(source_, el_.tag, fmt::format("{} is not a 2-byte US in {}", names[el_.element - 0x0100], file_));
  const unsigned value = u16(b_ + 8, el_.le);
  (el_.element == 0x0100   ? current.bits_allocated
   : el_.element == 0x0101 ? current.bits_stored
                           : current.high_bit) = value;
}

/// The transfer syntax of the data set (0002,0010): its VR and byte order, and whether
/// Pixel Data is encapsulated. A deflated data set is not walkable here.
DicomWalk::Next DicomWalk::transfer_syntax() {
  std::string syntax(el_.length, '\0');
  if (!read_at(offset_, reinterpret_cast<unsigned char*>(syntax.data()), el_.length)) return Next::stop;
  syntax = trim_end(std::move(syntax), dicom_padding);
  if (syntax == "1.2.840.10008.1.2.1.99") return Next::deflated;
  explicit_vr_ = syntax != "1.2.840.10008.1.2";
  little_ = syntax != "1.2.840.10008.1.2.2";
  encapsulated_ = syntax != "1.2.840.10008.1.2" && syntax != "1.2.840.10008.1.2.1" && syntax != "1.2.840.10008.1.2.2";
  return Next::element;
}

void DicomWalk::pop() {
  if (frames_.back().kind == Kind::item) check_pixel_module(frames_.back());
  frames_.pop_back();
}

void DicomWalk::pop_until(Kind kind) {
  while (frames_.size() > 1) {
    const Kind k = frames_.back().kind;
    pop();
    if (k == kind || (kind == Kind::sequence && k == Kind::fragments)) break;
  }
}

/// A partial data element header at the end (1..7 bytes): GDCM fails to read its VR,
/// retries the data set as VR16 explicit and asserts ("Should not happen", found by
/// fuzz_dicom).
void DicomWalk::check_trailing_bytes() {
  if (offset_ >= size_) return;
  std::string where = "data set";
  if (size_ - offset_ >= 4 && read_at(offset_, b_, 4)) {
    const bool le = u16(b_, true) == 0x0002 || little_;
    where = fmt::format("({:04X},{:04X})", u16(b_, le), u16(b_ + 2, le));
  }
  throw InputError(source_, where,
                   fmt::format("{} ends inside a data element header: {} bytes after byte {} (a header needs 8)", file_,
                               size_ - offset_, offset_));
}

void DicomWalk::finish() {
  check_image();
  check_trailing_bytes();
  // GDCM asserts on a file that ends inside or right after its meta information.
  if (!dataset_seen_) throw InputError(source_, file_ + " holds no data set after its file meta information");
  while (frames_.size() > 1) pop();
  check_pixel_module(frames_.front());
  check_rt_dose();
}

/// The element's value as text, without its trailing padding.
std::string DicomWalk::value_string() {
  std::string value(el_.length, '\0');
  if (!read_at(offset_, reinterpret_cast<unsigned char*>(value.data()), el_.length))
    throw InputError(source_, el_.tag, fmt::format("cannot read this data element of {}", file_));
  return trim_end(std::move(value), dicom_padding);
}

/// The element's value as a US, 0 when it is not 2 bytes long.
unsigned DicomWalk::us() { return el_.length == 2 && read_at(offset_, b_ + 8, 2) ? u16(b_ + 8, el_.le) : 0u; }

} // namespace focal::detail
