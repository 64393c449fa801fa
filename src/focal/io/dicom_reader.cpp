// DICOM series: a folder of slices (GDCMSeriesFileNames groups and orders them by
// ImagePositionPatient), or one (multi-frame) file. Each slice is read with GDCMImageIO,
// which applies RescaleSlope/RescaleIntercept, so values arrive in data units (e.g. HU).
//
// World space is DICOM's patient space (LPS: +x left, +y posterior, +z superior, mm) as
// the file states it: origin = ImagePositionPatient of the first slice, direction columns
// = ImageOrientationPatient row/column cosines and the slice normal, slice spacing = the
// distance between consecutive positions along that normal (DESIGN §1).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include <glm/geometric.hpp>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmVR.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>

#include <focal/core/error.h>
#include <focal/io/itk_voxel_type.h>
#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

struct Slice {
  std::string file;
  glm::dvec3 position{0.0};
  double along_normal = 0.0;
};

/// What check_element_lengths learns about a file's top-level data set on its walk: GDCM
/// (through ITK) gets some of these wrong, so focal applies them itself.
struct DicomFacts {
  bool little_endian = true;                ///< the data set's byte order (transfer syntax)
  unsigned bits_allocated = 0;              ///< (0028,0100); 0 when absent
  std::optional<std::string> pixel_spacing; ///< (0028,0030), as stored
};

struct Series {
  VolumeInfo info;
  std::vector<Slice> slices;                ///< sorted along the slice normal
  VoxelType read_type = VoxelType::float32; ///< type GDCMImageIO::Read writes (after rescale)
  int slice_depth = 1;                      ///< frames per file (1 for a classic series)
  DicomFacts facts;                         ///< of the first file
};

/// The VR (or "US/SS") of the image attributes GDCM reads through gdcm::Attribute; empty
/// for other tags.
std::string_view image_attribute_vr(std::uint32_t tag) {
  switch (tag) {
  case 0x00180050:              // SliceThickness
  case 0x00180088:              // SpacingBetweenSlices
  case 0x00200032:              // ImagePositionPatient
  case 0x00200037:              // ImageOrientationPatient
  case 0x00280030:              // PixelSpacing
  case 0x00281050:              // WindowCenter
  case 0x00281051:              // WindowWidth
  case 0x00281052:              // RescaleIntercept
  case 0x00281053: return "DS"; // RescaleSlope
  case 0x00280005:              // ImageDimensions (ACR-NEMA, read by GDCM's ReadACRNEMAImage)
  case 0x00280200:              // ImageLocation (ACR-NEMA)
  case 0x00280002:              // SamplesPerPixel
  case 0x00280006:              // PlanarConfiguration
  case 0x00280010:              // Rows
  case 0x00280011:              // Columns
  case 0x00280100:              // BitsAllocated
  case 0x00280101:              // BitsStored
  case 0x00280102:              // HighBit
  case 0x00280103: return "US"; // PixelRepresentation
  case 0x00280004: return "CS"; // PhotometricInterpretation
  case 0x00280008:              // NumberOfFrames
  case 0x00280034: return "IS"; // PixelAspectRatio
  case 0x00281054: return "LO"; // RescaleType
  case 0x00281101:              // palette colour lookup table descriptors
  case 0x00281102:
  case 0x00281103: return "US/SS";
  default: return {};
  }
}

/// The VR GDCM's dictionary gives the tag when the file's explicit VR `vr` is not
/// compatible with it, in the groups whose attributes GDCM's ImageHelper reads through
/// gdcm::Attribute (image pixel, frame of reference, acquisition, NM/PET, RT image and
/// dose): gdcm::Attribute asserts that the two are compatible (fuzz_dicom, crash-9e60dfbe:
/// FrameIncrementPointer (0028,0009) as IS instead of AT). Empty when the VR is allowed,
/// for tags the dictionary does not know, and for other groups.
std::string dictionary_vr_mismatch(std::uint16_t group, std::uint16_t element, std::string_view vr) {
  if (group != 0x0018 && group != 0x0020 && group != 0x0028 && group != 0x0054 && group != 0x3002 && group != 0x3004)
    return {};
  // group lengths (always UL): GDCM's GetDictEntry answers them from one shared static entry
  // it rewrites on each call, which concurrent readers would race on
  if (element == 0x0000) return {};
  const gdcm::VR expected = gdcm::Global::GetInstance().GetDicts().GetDictEntry(gdcm::Tag(group, element)).GetVR();
  if (expected == gdcm::VR::INVALID || expected == gdcm::VR::VR_END) return {};
  const std::string code(vr);
  const gdcm::VR::VRType found = gdcm::VR::GetVRTypeFromFile(code.c_str());
  if (found == gdcm::VR::INVALID || found == gdcm::VR::VR_END) return {}; // refused as invalid by the walk
  return expected.Compatible(gdcm::VR(found)) ? std::string() : std::string(gdcm::VR::GetVRString(expected));
}

/// GDCM allocates each data element's declared length before reading it, so a 100-byte
/// file claiming a 4 GB element allocates 4 GB (found by fuzz_dicom, docs/robustness.md).
/// This walks the elements (explicit/implicit VR, little/big endian, nested sequences and
/// encapsulated fragments) and checks every defined length against the bytes left in the
/// file before GDCM sees it. Deflated datasets are left to GDCM.
DicomFacts check_element_lengths(const std::string& file, const std::string& source) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), std::fclose);
  if (!f) throw InputError(source, "cannot open " + file);
  const std::uintmax_t size = file_size_checked(file, source);
  const auto read_at = [&](std::uintmax_t offset, unsigned char* out, std::size_t n) {
    return fseeko(f.get(), static_cast<off_t>(offset), SEEK_SET) == 0 && std::fread(out, 1, n, f.get()) == n;
  };
  const auto u16 = [](const unsigned char* b, bool little) {
    return static_cast<unsigned>(little ? b[0] | b[1] << 8 : b[1] | b[0] << 8);
  };
  const auto u32 = [](const unsigned char* b, bool little) {
    return little
               ? std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24
               : std::uint32_t{b[3]} | std::uint32_t{b[2]} << 8 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[0]} << 24;
  };
  constexpr std::uint32_t undefined = 0xFFFFFFFFu;
  unsigned char b[12];
  std::uintmax_t offset = 0;
  if (size >= 132 && read_at(128, b, 4) && std::memcmp(b, "DICM", 4) == 0) offset = 132;
  // Without a preamble: explicit VR when the first VR field holds two capitals.
  bool explicit_vr = read_at(offset, b, 6) && std::isupper(b[4]) && std::isupper(b[5]);
  bool little = true;
  // Nesting: the dataset, sequences, items and encapsulated pixel data, each with its end
  // (UINTMAX_MAX: undefined length, closed by a delimiter) and the last tag seen in it.
  enum class Kind { dataset, sequence, item, fragments };
  struct Frame {
    Kind kind;
    std::uintmax_t end;
    std::uint32_t last = 0;
    // The image pixel module of this data set (the file's, or an icon image's item).
    std::optional<unsigned> bits_allocated, bits_stored, high_bit;
    bool pixel_data = false;
  };
  constexpr std::uintmax_t open_end = UINTMAX_MAX;
  std::vector<Frame> frames{{Kind::dataset, size}};
  bool dataset_seen = false;
  DicomFacts facts;
  // Top-level attributes GDCM combines without checking them (it asserts instead).
  bool number_of_frames = false;
  struct { // the top-level image's size, for the Pixel Data check
    unsigned rows = 0, columns = 0, samples = 1, bits = 0;
    long frames = 1;
    std::optional<std::uint64_t> pixel_bytes; ///< native (not encapsulated) Pixel Data length
    unsigned bits_stored = 0, pixel_representation = 0;
    bool monochrome1 = false;
    double slope = 1.0, intercept = 0.0;
  } image;
  std::optional<std::size_t> grid_frame_offsets; // values in (3004,000C), when not empty
  std::string sop_class;                         // (0002,0002), else (0008,0016)
  // GDCM's PixelFormat asserts BitsStored <= BitsAllocated and HighBit < BitsStored; its
  // setters keep those only when BitsAllocated is non-zero (a missing BitsAllocated is 0
  // while BitsStored stays at its default 8: found by fuzz_dicom, crash-458d53ad). Checked
  // for every data set with Pixel Data, and for the file's data set if it has any of them.
  const auto check_pixel_module = [&](const Frame& fr) {
    const bool top = fr.kind == Kind::dataset;
    if (!fr.pixel_data && !(top && (fr.bits_allocated || fr.bits_stored || fr.high_bit))) return;
    const std::string_view which = top ? "" : " (in a nested image)";
    if (!fr.bits_allocated)
      throw InputError(source, "(0028,0100)", fmt::format("BitsAllocated is missing{} in {}", which, file));
    const unsigned ba = *fr.bits_allocated;
    if (ba != 1 && ba != 8 && ba != 16 && ba != 32 && ba != 64)
      throw InputError(source, "(0028,0100)",
                       fmt::format("BitsAllocated {}{} (expected 1, 8, 16, 32 or 64) in {}", ba, which, file));
    if (fr.bits_stored && (*fr.bits_stored == 0 || *fr.bits_stored > ba))
      throw InputError(
          source, "(0028,0101)",
          fmt::format("BitsStored {}{} (expected 1..BitsAllocated {}) in {}", *fr.bits_stored, which, ba, file));
    if (fr.high_bit && *fr.high_bit >= ba)
      throw InputError(source, "(0028,0102)",
                       fmt::format("HighBit {}{} (expected < BitsAllocated {}) in {}", *fr.high_bit, which, ba, file));
    // GDCM masks unused high bits only in 16-bit words; for wider pixels its RAW codec asserts
    // in ImageCodec::DoOverlayCleanup (fuzz_dicom, crash-dcd95f63).
    if (ba > 16 && fr.bits_stored && *fr.bits_stored != ba)
      throw InputError(source, "(0028,0101)",
                       fmt::format("BitsStored {}{} with BitsAllocated {}: unused bits in pixels wider than 16 bits "
                                   "are not supported (GDCM cannot mask them) in {}",
                                   *fr.bits_stored, which, ba, file));
    if (top) facts.bits_allocated = ba;
  };
  const auto pop = [&] {
    if (frames.back().kind == Kind::item) check_pixel_module(frames.back());
    frames.pop_back();
  };
  // File meta group length (0002,0000): where the meta information ends (PS3.10 §7.1); GDCM
  // switches to the data set's transfer syntax there, so the meta elements must end exactly
  // at that byte.
  std::optional<std::uintmax_t> meta_end;
  bool encapsulated = false; // a compressed transfer syntax: Pixel Data must be fragments
  const auto pop_until = [&](Kind kind) {
    while (frames.size() > 1) {
      const Kind k = frames.back().kind;
      pop();
      if (k == kind || (kind == Kind::sequence && k == Kind::fragments)) break;
    }
  };
  while (offset + 8 <= size && read_at(offset, b, 8)) {
    while (frames.size() > 1 && offset >= frames.back().end) pop();
    const bool meta = u16(b, true) == 0x0002; // group 0002 is always explicit VR little endian
    const bool le = meta || little, ex = meta || explicit_vr;
    const unsigned group = u16(b, le), element = u16(b + 2, le);
    const std::string tag = fmt::format("({:04X},{:04X})", group, element);
    if (!meta && !dataset_seen && meta_end && offset != *meta_end)
      throw InputError(source, "(0002,0000)",
                       fmt::format("the file meta information ends at byte {} but its group length says {} in {}",
                                   offset, *meta_end, file));
    offset += 8;
    if (group == 0xFFFE) { // items and delimiters: 4-byte length, no VR
      const std::uint32_t length = u32(b + 4, le);
      // only items inside sequences / fragment lists and their delimiters (PS3.5 §7.5);
      // GDCM asserts on any other (FFFE,xxxx) tag
      const Kind inside = frames.back().kind;
      const bool nested = frames.size() > 1;
      if (element != 0xE000 && element != 0xE00D && element != 0xE0DD)
        throw InputError(source, tag, fmt::format("not an item or delimiter tag in {}", file));
      if (element == 0xE000 && inside != Kind::sequence && inside != Kind::fragments)
        throw InputError(source, tag, fmt::format("item outside a sequence in {}", file));
      if (element != 0xE000 && !nested)
        throw InputError(source, tag, fmt::format("delimiter outside a sequence in {}", file));
      if (element == 0xE00D) pop_until(Kind::item);
      if (element == 0xE0DD) pop_until(Kind::sequence);
      if (element != 0xE000) continue;
      if (length != undefined && length > size - offset)
        throw InputError(source, tag,
                         fmt::format("item claims {} bytes but {} has only {} left", length, file, size - offset));
      if (frames.back().kind == Kind::fragments)
        offset += length == undefined ? 0 : length; // a fragment: raw bytes
      else
        frames.push_back({Kind::item, length == undefined ? open_end : offset + length}); // a dataset: walk in
      continue;
    }
    dataset_seen = dataset_seen || !meta;
    // Tags ascend within a dataset (PS3.5 §7.1); GDCM asserts on some that do not.
    const std::uint32_t tag_number = std::uint32_t{group} << 16 | element;
    if (tag_number <= frames.back().last && frames.back().last != 0)
      throw InputError(source, tag, fmt::format("data elements out of order in {}", file));
    frames.back().last = tag_number;
    if (tag_number == 0x7FE00010 && (frames.back().kind == Kind::dataset || frames.back().kind == Kind::item))
      frames.back().pixel_data = true;
    std::uint32_t length;
    bool sequence = false, long_form = false;
    if (ex) {
      // A VR outside the standard's list is corrupt: GDCM would re-read the element as
      // implicit VR (its fallback for broken files), where lengths come from other bytes.
      static constexpr std::string_view short_vrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO",
                                                       "LT", "PN", "SH", "SL", "SS", "ST", "TM", "UI", "UL", "US"};
      static constexpr std::string_view long_vrs[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                                      "SV", "UC", "UN", "UR", "UT", "UV"};
      const std::string_view vr(reinterpret_cast<const char*>(b) + 4, 2);
      // GDCM reads the image attributes with gdcm::Attribute, which asserts that the
      // element's VR is the dictionary's (found by fuzz_dicom: (0028,0006) as CS); UN
      // (unknown, as pydicom's rtdose_rle.dcm stores SliceThickness) is compatible with any.
      if (const std::string_view expected = image_attribute_vr(std::uint32_t{group} << 16 | element);
          !expected.empty() && vr != "UN" && expected.find(vr) == std::string_view::npos)
        throw InputError(source, tag, fmt::format("value representation {} (expected {}) in {}", vr, expected, file));
      if (const std::string dict_vr = dictionary_vr_mismatch(group, element, vr); !dict_vr.empty())
        throw InputError(
            source, tag,
            fmt::format("value representation {} (the DICOM dictionary gives {}) in {}", vr, dict_vr, file));
      sequence = vr == "SQ";
      long_form = std::find(std::begin(long_vrs), std::end(long_vrs), vr) != std::end(long_vrs);
      if (!long_form && std::find(std::begin(short_vrs), std::end(short_vrs), vr) == std::end(short_vrs))
        throw InputError(source, tag, fmt::format("invalid value representation in {}", file));
      if (long_form) {
        if (offset + 4 > size || !read_at(offset, b + 8, 4))
          throw InputError(source, tag, fmt::format("{} ends inside the header of this data element", file));
        length = u32(b + 8, le);
        offset += 4;
      } else {
        length = u16(b + 6, le);
      }
    } else {
      length = u32(b + 4, le);
    }
    // PS3.5 A.4: a compressed transfer syntax encapsulates Pixel Data (undefined length,
    // fragments). GDCM's ImageChangeTransferSyntax fails on native pixels under an RLE
    // syntax and leaks its codec (found by fuzz_dicom, leak-7fbe96b2).
    if (tag_number == 0x7FE00010 && frames.size() == 1 && encapsulated && length != undefined)
      throw InputError(source, tag,
                       fmt::format("Pixel Data is not encapsulated (a defined length of {} bytes) but the transfer "
                                   "syntax is a compressed one in {}",
                                   length, file));
    if (length == undefined) { // implicit VR: only sequences have undefined length
      frames.push_back({ex && !sequence ? Kind::fragments : Kind::sequence, open_end});
      continue;
    }
    if (length > size - offset)
      throw InputError(
          source, tag,
          fmt::format("data element claims {} bytes but {} has only {} left", length, file, size - offset));
    if (meta && frames.size() == 1) {
      if (element == 0x0000) {
        if (!ex || std::string_view(reinterpret_cast<const char*>(b) + 4, 2) != "UL" || length != 4 ||
            !read_at(offset, b + 8, 4))
          throw InputError(source, tag, fmt::format("file meta group length is not a 4-byte UL in {}", file));
        const std::uint32_t group_length = u32(b + 8, true);
        if (group_length > size - offset - 4)
          throw InputError(source, tag,
                           fmt::format("file meta group length {} but {} has only {} bytes after it", group_length,
                                       file, size - offset - 4));
        meta_end = offset + 4 + group_length;
      } else if (meta_end && offset + length > *meta_end) {
        throw InputError(source, tag,
                         fmt::format("file meta element ends at byte {}, past the end of the file meta information "
                                     "at byte {} given by (0002,0000) in {}",
                                     offset + length, *meta_end, file));
      }
    }
    if (group == 0x0028 && element == 0x0002) { // SamplesPerPixel, in any (icon) image
      // GDCM's PixelFormat::SetSamplesPerPixel asserts spp <= 4 (found by fuzz_dicom).
      if (length != 2 || !read_at(offset, b + 8, 2))
        throw InputError(source, tag, fmt::format("SamplesPerPixel is not a 2-byte US in {}", file));
      const unsigned samples = u16(b + 8, le);
      if (samples != 1 && samples != 3 && samples != 4)
        throw InputError(source, tag, fmt::format("SamplesPerPixel {} (expected 1, 3 or 4) in {}", samples, file));
    }
    const auto value_string = [&] {
      std::string value(length, '\0');
      if (!read_at(offset, reinterpret_cast<unsigned char*>(value.data()), length))
        throw InputError(source, tag, fmt::format("cannot read this data element of {}", file));
      while (!value.empty() && (value.back() == '\0' || value.back() == ' ')) value.pop_back();
      return value;
    };
    Frame& current = frames.back();
    if (group == 0x0028 && (element == 0x0100 || element == 0x0101 || element == 0x0102) &&
        current.kind != Kind::sequence && current.kind != Kind::fragments) {
      static constexpr const char* names[] = {"BitsAllocated", "BitsStored", "HighBit"};
      if (length != 2 || !read_at(offset, b + 8, 2))
        throw InputError(source, tag, fmt::format("{} is not a 2-byte US in {}", names[element - 0x0100], file));
      const unsigned value = u16(b + 8, le);
      (element == 0x0100 ? current.bits_allocated : element == 0x0101 ? current.bits_stored : current.high_bit) = value;
    }
    if (frames.size() == 1) { // the file's own data set
      const auto us = [&] { return length == 2 && read_at(offset, b + 8, 2) ? u16(b + 8, le) : 0u; };
      if (tag_number == 0x00280002) image.samples = us();
      if ((tag_number == 0x00280010 || tag_number == 0x00280011) && length != 2) // GDCM reads 2 bytes of any length
        throw InputError(source, tag,
                         fmt::format("{} is not a 2-byte US in {}", element == 0x0010 ? "Rows" : "Columns", file));
      // GDCM's ReadACRNEMAImage handles ImageDimensions 2 and 3 and otherwise asserts on any
      // RecognitionCode but "ACR-NEMA 1.0/2.0" (found by fuzz_dicom)
      if (tag_number == 0x00280005 && length == 2 && us() != 2 && us() != 3)
        throw InputError(source, tag, fmt::format("ImageDimensions {} (expected 2 or 3) in {}", us(), file));
      if (tag_number == 0x00080010 && length > 0 && length <= 64) { // RecognitionCode (ACR-NEMA, retired)
        const std::string code = value_string();
        if (!code.empty() && code != "ACR-NEMA 1.0" && code != "ACR-NEMA 2.0")
          throw InputError(
              source, tag,
              fmt::format("RecognitionCode \"{}\" (expected ACR-NEMA 1.0 or 2.0) in {}",
                          code.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ-. 0123456789") == std::string::npos
                              ? code
                              : std::string("(not text)"),
                          file));
      }
      if (tag_number == 0x00280010) image.rows = us();
      if (tag_number == 0x00280011) image.columns = us();
      if (tag_number == 0x00280100) image.bits = us();
      if (tag_number == 0x00280008 && length <= 16) {
        const std::string v = value_string();
        image.frames = std::max(1L, std::strtol(v.c_str(), nullptr, 10));
      }
      if (tag_number == 0x7FE00010 && !encapsulated) image.pixel_bytes = length;
      if (tag_number == 0x00280101) image.bits_stored = us();
      if (tag_number == 0x00280103) image.pixel_representation = us();
      if ((tag_number == 0x00281052 || tag_number == 0x00281053) && length <= 64) {
        // a DS (PS3.5 6.2): a decimal number, blanks around it; GDCM reads garbage as some number
        const std::string text = value_string();
        const char* name = element == 0x1052 ? "RescaleIntercept" : "RescaleSlope";
        std::size_t first = text.find_first_not_of(' ');
        double v = 0.0;
        const char* begin = text.c_str() + (first == std::string::npos ? text.size() : first);
        char* end = nullptr;
        v = std::strtod(begin, &end);
        if (end == begin || std::string_view(end).find_first_not_of(' ') != std::string_view::npos ||
            text.find_first_not_of("0123456789+-.eE ") != std::string::npos || !std::isfinite(v)) {
          std::string shown; // control characters escaped
          for (const char c : text)
            shown += std::isprint(static_cast<unsigned char>(c))
                         ? std::string(1, c)
                         : fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
          throw InputError(source, tag, fmt::format("{} \"{}\" is not a decimal number in {}", name, shown, file));
        }
        (element == 0x1052 ? image.intercept : image.slope) = v;
      }
      // focal reads scalar images only; GDCM asserts on a PALETTE COLOR image without its
      // lookup tables (found by fuzz_dicom), so colour is refused before GDCM sees it
      if (tag_number == 0x00280004 && length <= 64) {
        const std::string photometric = value_string();
        if (photometric != "MONOCHROME1" && photometric != "MONOCHROME2")
          throw InputError(source, "PhotometricInterpretation",
                           fmt::format("colour DICOM images are not supported (expected MONOCHROME, got \"{}\") in {}",
                                       photometric, file));
        image.monochrome1 = photometric == "MONOCHROME1";
      }
      if (tag_number == 0x00280008) number_of_frames = true;
      if (tag_number == 0x3004000C && length > 0) {
        const std::string value = value_string();
        grid_frame_offsets =
            value.empty() ? 0 : 1 + static_cast<std::size_t>(std::count(value.begin(), value.end(), '\\'));
      }
      if (tag_number == 0x00280030 && length <= 64) facts.pixel_spacing = value_string();
      if ((tag_number == 0x00020002 || (tag_number == 0x00080016 && sop_class.empty())) && length <= 64)
        sop_class = value_string();
    }
    if (meta && element == 0x0010) { // transfer syntax of the dataset
      std::string syntax(length, '\0');
      if (!read_at(offset, reinterpret_cast<unsigned char*>(syntax.data()), length)) break;
      while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' ')) syntax.pop_back();
      if (syntax == "1.2.840.10008.1.2.1.99") return facts; // deflated: not walkable here
      explicit_vr = syntax != "1.2.840.10008.1.2";
      little = syntax != "1.2.840.10008.1.2.2";
      encapsulated =
          syntax != "1.2.840.10008.1.2" && syntax != "1.2.840.10008.1.2.1" && syntax != "1.2.840.10008.1.2.2";
    }
    if (sequence)
      frames.push_back({Kind::sequence, offset + length}); // a defined-length sequence: walk into its items
    else
      offset += length;
  }
  // Native Pixel Data shorter than the image it describes: GDCM's RAW codec copies the
  // image's size from it and reads past its buffer (heap overflow, found by fuzz_dicom).
  // ITK's GDCMImageIO asserts that the type the rescale maps the stored range into (GDCM's
  // Rescaler: the smallest integer type holding slope·[min, max] + intercept, float when
  // slope or intercept is fractional) is not smaller than the stored type (found by
  // fuzz_dicom: BitsStored 1 of 16 with a slope of 2).
  // GDCM inverts MONOCHROME1 pixels to MONOCHROME2 for ITK and asserts on signed 16-bit
  // pixels with BitsStored 12 (ImageCodec::DoInvertMonochrome; fuzz_dicom, crash-f0c499a8).
  if (image.monochrome1 && image.pixel_representation != 0 && image.bits == 16 && image.bits_stored == 12)
    throw InputError(
        source, "(0028,0101)",
        fmt::format("signed 12-bit MONOCHROME1 pixels are not supported (GDCM cannot invert them) in {}", file));
  if (image.bits && image.bits_stored && (image.slope != 1.0 || image.intercept != 0.0) &&
      image.slope == std::floor(image.slope) && image.intercept == std::floor(image.intercept) &&
      image.bits_stored <= 32) {
    const bool is_signed = image.pixel_representation != 0; // GDCM: any non-zero value is signed
    const double span = std::ldexp(1.0, static_cast<int>(image.bits_stored) - (is_signed ? 1 : 0));
    const double lo = is_signed ? -span : 0.0, hi = span - 1.0;
    const double a = image.slope * lo + image.intercept, b = image.slope * hi + image.intercept;
    const double out_lo = std::min(a, b), out_hi = std::max(a, b);
    const unsigned out_bits = out_lo >= 0.0 ? (out_hi <= 255.0     ? 8
                                               : out_hi <= 65535.0 ? 16
                                                                   : 32)
                                            : (out_lo >= -128.0 && out_hi <= 127.0       ? 8
                                               : out_lo >= -32768.0 && out_hi <= 32767.0 ? 16
                                                                                         : 32);
    if (out_bits < image.bits && image.bits <= 32)
      throw InputError(source, "(0028,1053)",
                       fmt::format("RescaleSlope {} and RescaleIntercept {} map the {}-bit stored range into {}-bit "
                                   "values, narrower than BitsAllocated {}: ITK cannot read this rescale in {}",
                                   image.slope, image.intercept, image.bits_stored, out_bits, image.bits, file));
  }
  if (image.pixel_bytes) {
    const std::uint64_t bits = static_cast<std::uint64_t>(image.rows) * image.columns * image.samples *
                               static_cast<std::uint64_t>(image.frames) * image.bits;
    if (*image.pixel_bytes < (bits + 7) / 8)
      throw InputError(source, "(7FE0,0010)",
                       fmt::format("Pixel Data holds {} bytes but Rows × Columns × SamplesPerPixel × "
                                   "NumberOfFrames × BitsAllocated ({} × {} × {} × {} × {} bits) needs {} in {}",
                                   *image.pixel_bytes, image.rows, image.columns, image.samples, image.frames,
                                   image.bits, (bits + 7) / 8, file));
  }
  // A partial data element header at the end (1..7 bytes): GDCM fails to read its VR, retries
  // the data set as VR16 explicit and asserts ("Should not happen", found by fuzz_dicom).
  if (offset < size) {
    std::string where = "data set";
    if (size - offset >= 4 && read_at(offset, b, 4)) {
      const bool le = u16(b, true) == 0x0002 || little;
      where = fmt::format("({:04X},{:04X})", u16(b, le), u16(b + 2, le));
    }
    throw InputError(source, where,
                     fmt::format("{} ends inside a data element header: {} bytes after byte {} (a header needs 8)",
                                 file, size - offset, offset));
  }
  // GDCM asserts on a file that ends inside or right after its meta information.
  if (!dataset_seen) throw InputError(source, file + " holds no data set after its file meta information");
  while (frames.size() > 1) pop();
  check_pixel_module(frames.front());
  // RT Dose: GDCM takes the slice spacing from GridFrameOffsetVector and reads
  // NumberOfFrames and the first two offsets there without looking whether they exist
  // (gdcm::ImageHelper::GetSpacingValue asserts: pydicom's rtdose_1frame.dcm, a single
  // frame without NumberOfFrames, aborted focal).
  if (sop_class == "1.2.840.10008.5.1.4.1.1.481.2" && grid_frame_offsets) {
    if (!number_of_frames)
      throw InputError(source, "(0028,0008)",
                       fmt::format("RT Dose with a GridFrameOffsetVector (3004,000C) but no NumberOfFrames: GDCM "
                                   "cannot read such a file (expected NumberOfFrames with one offset per frame) in {}",
                                   file));
    if (*grid_frame_offsets < 2)
      throw InputError(source, "(3004,000C)",
                       fmt::format("GridFrameOffsetVector has {} value(s) (GDCM needs at least 2) in {}",
                                   *grid_frame_offsets, file));
  }
  facts.little_endian = little;
  return facts;
}

struct Header {
  itk::GDCMImageIO::Pointer io;
  DicomFacts facts;
};

Header read_header(const std::string& file, const std::string& source) {
  Header h{itk::GDCMImageIO::New(), check_element_lengths(file, source)};
  h.io->SetFileName(file);
  if (!h.io->CanReadFile(file.c_str())) throw InputError(source, file + " is not a readable DICOM file");
  h.io->ReadImageInformation();
  return h;
}

/// PixelSpacing (0028,0030) = [between rows (y), between columns (x)] in mm, as
/// (x, y). GDCM takes in-plane spacing from other attributes for some SOP classes (and 1 mm
/// for secondary captures), so focal uses PixelSpacing itself wherever the file has one.
std::optional<glm::dvec2> pixel_spacing(const DicomFacts& facts, const std::string& file, const std::string& source) {
  if (!facts.pixel_spacing || facts.pixel_spacing->empty()) return std::nullopt;
  const std::string& text = *facts.pixel_spacing;
  double values[2] = {0, 0};
  const char* p = text.c_str();
  int count = 0;
  for (; count < 3; ++count) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    if (count < 2) values[count] = v;
    p = end;
    while (*p == ' ') ++p;
    if (*p != '\\') {
      ++count;
      break;
    }
    ++p;
  }
  if (count != 2 || *p != '\0' || !std::isfinite(values[0]) || !std::isfinite(values[1]) || !(values[0] > 0) ||
      !(values[1] > 0))
    throw InputError(source, "(0028,0030)",
                     fmt::format("PixelSpacing \"{}\" (expected two positive numbers, row\\column spacing in mm) in {}",
                                 text, file));
  return glm::dvec2(values[1], values[0]);
}

/// Undoes what GDCM gets wrong in the pixels it decodes: big endian voxels wider than 16
/// bits come out with only their 16-bit words swapped (bytes B A D C of A B C D: GDCM's raw
/// codec swaps 16-bit words whatever BitsAllocated is), and 1-bit pixels come out as 0/255.
void fix_pixels(std::byte* pixels, std::size_t voxels, VoxelType type, const DicomFacts& facts) {
  const std::size_t size = voxel_size(type);
  if (!facts.little_endian && facts.bits_allocated > 16 && size * 8 == facts.bits_allocated) {
    for (std::size_t i = 0; i < voxels; ++i) {
      std::byte* v = pixels + i * size;
      for (std::size_t lo = 0, hi = size - 2; lo < hi; lo += 2, hi -= 2) {
        std::swap(v[lo], v[hi]);
        std::swap(v[lo + 1], v[hi + 1]);
      }
    }
  }
  if (facts.bits_allocated == 1 && size == 1)
    for (std::size_t i = 0; i < voxels; ++i) pixels[i] = pixels[i] != std::byte{0} ? std::byte{1} : std::byte{0};
}

Series scan_series(const std::string& path) {
  Series s;
  std::vector<std::string> files;
  if (std::filesystem::is_directory(path)) {
    // GDCM's scanner parses every file of the folder: check the DICOM ones first (files
    // without the "DICM" magic are not walked: a readme.txt is no error).
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
      if (!entry.is_regular_file(ec)) continue;
      char magic[4] = {};
      std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(entry.path().c_str(), "rb"), std::fclose);
      if (f && fseeko(f.get(), 128, SEEK_SET) == 0 && std::fread(magic, 1, 4, f.get()) == 4 &&
          std::memcmp(magic, "DICM", 4) == 0)
        check_element_lengths(entry.path().string(), path);
    }
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(false);
    names->SetDirectory(path);
    const auto uids = names->GetSeriesUIDs();
    if (uids.empty()) throw InputError(path, "no DICOM series found in the folder");
    // Several series in one folder: take the one with the most slices.
    for (const auto& uid : uids) {
      auto candidate = names->GetFileNames(uid);
      if (candidate.size() > files.size()) files = candidate;
    }
  } else {
    files = {path};
  }
  if (files.empty()) throw InputError(path, "no DICOM files found");
  const Header first_header = read_header(files[0], path);
  const auto& first = first_header.io;
  s.facts = first_header.facts;
  if (first->GetNumberOfComponents() != 1)
    throw InputError(path, "PhotometricInterpretation", "colour DICOM images are not supported (expected MONOCHROME)");
  const auto stored = to_voxel_type(first->GetInternalComponentType());
  const auto read = to_voxel_type(first->GetComponentType());
  if (!stored || !read) throw InputError(path, "BitsAllocated", "unsupported pixel type");
  // GDCM swaps big endian pixels as 16-bit words (fix_pixels puts the bytes right); once
  // ITK has rescaled such wrong integers to float, nothing can.
  if (!s.facts.little_endian && s.facts.bits_allocated > 16 && stored != read)
    throw InputError(path, "(0028,0100)",
                     fmt::format("big endian pixels with BitsAllocated {} and a rescale (RescaleSlope/Intercept) "
                                 "are not supported: GDCM decodes them wrongly in {}",
                                 s.facts.bits_allocated, files[0]));
  s.read_type = *read;
  s.info.path = path;
  s.info.format = "DICOM";
  s.info.stored_type = *stored;
  s.info.rescale_slope = first->GetRescaleSlope();
  s.info.rescale_intercept = first->GetRescaleIntercept();
  std::string syntax;
  s.info.compression = first->GetValueFromTag("0002|0010", syntax) ? syntax : "unknown";
  while (!s.info.compression.empty() && (s.info.compression.back() == ' ' || s.info.compression.back() == '\0'))
    s.info.compression.pop_back();
  VolumeGeometry& g = s.info.geometry;
  const int depth = first->GetNumberOfDimensions() > 2 ? static_cast<int>(first->GetDimensions(2)) : 1;
  s.slice_depth = depth;
  g.dims = {static_cast<int>(first->GetDimensions(0)), static_cast<int>(first->GetDimensions(1)), depth};
  for (int axis = 0; axis < 3; ++axis) {
    g.spacing[axis] = axis < static_cast<int>(first->GetNumberOfDimensions()) ? first->GetSpacing(axis) : 1.0;
    const auto column = first->GetDirection(axis);
    for (int row = 0; row < 3 && row < static_cast<int>(column.size()); ++row) g.direction[axis][row] = column[row];
  }
  if (const auto in_plane = pixel_spacing(s.facts, files[0], path)) {
    g.spacing.x = in_plane->x;
    g.spacing.y = in_plane->y;
  }
  const glm::dvec3 normal = g.direction[2];
  for (const auto& file : files) {
    const auto io = file == files[0] ? first : read_header(file, path).io;
    if (io->GetDimensions(0) != first->GetDimensions(0) || io->GetDimensions(1) != first->GetDimensions(1))
      throw InputError(path, "Rows/Columns", file + " has a different slice size than " + files[0]);
    if (io->GetComponentType() != first->GetComponentType())
      throw InputError(path, "BitsAllocated", file + " has a different pixel type than " + files[0]);
    Slice slice{file, {io->GetOrigin(0), io->GetOrigin(1), io->GetOrigin(2)}, 0.0};
    slice.along_normal = glm::dot(slice.position, normal);
    s.slices.push_back(slice);
  }
  std::stable_sort(s.slices.begin(), s.slices.end(),
                   [](const Slice& a, const Slice& b) { return a.along_normal < b.along_normal; });
  g.origin = s.slices.front().position;
  if (s.slices.size() > 1) {
    if (depth != 1) throw InputError(path, "NumberOfFrames", "a series of multi-frame files is not supported");
    const double step =
        (s.slices.back().along_normal - s.slices.front().along_normal) / static_cast<double>(s.slices.size() - 1);
    for (std::size_t k = 1; k < s.slices.size(); ++k) {
      const double gap = s.slices[k].along_normal - s.slices[k - 1].along_normal;
      if (!(step > 0) || std::abs(gap - step) > 0.01 * step + 1e-6)
        throw InputError(path, "ImagePositionPatient",
                         "slices are not evenly spaced (" + s.slices[k - 1].file + " → " + s.slices[k].file + ": " +
                             std::to_string(gap) + " mm, expected " + std::to_string(step) + " mm)");
    }
    g.spacing.z = step;
    g.dims.z = static_cast<int>(s.slices.size());
  }
  validate_spacing(g.spacing, path, "PixelSpacing");
  validate_placement(g.origin, g.direction, path, "ImageOrientationPatient");
  const std::size_t voxels = checked_voxel_count(g.dims, path, "Rows/Columns");
  s.info.stored_bytes = checked_mul(voxels, voxel_size(s.info.stored_type), path, "Rows/Columns", "byte count");
  return s;
}

} // namespace

VolumeInfo read_dicom_info(const std::string& path, const ReadOptions&) {
  try {
    return scan_series(path).info;
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("ITK could not read the DICOM data: ") + e.GetDescription());
  }
}

Volume read_dicom(const std::string& path, const ReadOptions& options) {
  try {
    const Series s = scan_series(path);
    const int frame = checked_frame(options, s.info.frame_count, path);
    const glm::ivec3 dims = s.info.geometry.dims;
    const std::size_t voxels = s.info.geometry.voxel_count();
    const std::size_t slice_voxels = static_cast<std::size_t>(dims.x) * dims.y * s.slice_depth;
    const std::size_t slice_bytes = checked_mul(slice_voxels, voxel_size(s.read_type), path, "Rows", "byte count");
    check_memory(
        checked_add(voxel_read_bytes(s.read_type, voxels, path, "Rows"), slice_bytes, path, "Rows", "byte count"),
        options, path);
    VoxelBuffer out(s.read_type, voxels);
    std::vector<std::byte> buffer(out.type() == s.read_type ? 0 : slice_bytes); // for a conversion to float
    const std::size_t kept_slice_bytes = slice_voxels * voxel_size(out.type());
    for (std::size_t k = 0; k < s.slices.size(); ++k) {
      const Header header = read_header(s.slices[k].file, path);
      const auto& io = header.io;
      itk::ImageIORegion region(io->GetNumberOfDimensions());
      for (unsigned axis = 0; axis < io->GetNumberOfDimensions(); ++axis) {
        region.SetIndex(axis, 0);
        region.SetSize(axis, io->GetDimensions(axis));
      }
      io->SetIORegion(region);
      if (static_cast<std::size_t>(io->GetImageSizeInBytes()) != slice_bytes)
        throw InputError(path, "PixelData", s.slices[k].file + " has an unexpected pixel data size");
      if (out.type() == s.read_type) { // straight into the volume
        io->Read(out.bytes() + k * kept_slice_bytes);
        fix_pixels(out.bytes() + k * kept_slice_bytes, slice_voxels, s.read_type, header.facts);
        continue;
      }
      io->Read(buffer.data());
      fix_pixels(buffer.data(), slice_voxels, s.read_type, header.facts);
      convert_to_float(buffer.data(), s.read_type, native_endian(), slice_voxels, 1.0, 0.0,
                       out.data<float>() + k * slice_voxels);
    }
    return make_volume(s.info, frame, std::move(out));
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("ITK could not read the DICOM data: ") + e.GetDescription());
  }
}

} // namespace focal::detail
