// The attributes the DICOM element walk collects from the file's own data set (one handler
// a tag, in a table), and the checks over them once the walk is done: GDCM combines these
// attributes without checking them and asserts instead.
#include <focal/io/dicom_walk.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::detail {

const DicomWalk::CollectedTag DicomWalk::k_collected[] = {
    {0x00280002, &DicomWalk::collect_samples},          {0x00280010, &DicomWalk::collect_rows_columns},
    {0x00280011, &DicomWalk::collect_rows_columns},     {0x00280005, &DicomWalk::collect_image_dimensions},
    {0x00080010, &DicomWalk::collect_recognition_code}, {0x00280100, &DicomWalk::collect_bits_allocated},
    {0x00280008, &DicomWalk::collect_number_of_frames}, {0x7FE00010, &DicomWalk::collect_pixel_data},
    {0x00280101, &DicomWalk::collect_bits_stored},      {0x00280103, &DicomWalk::collect_pixel_representation},
    {0x00281052, &DicomWalk::collect_rescale},          {0x00281053, &DicomWalk::collect_rescale},
    {0x00280004, &DicomWalk::collect_photometric},      {0x3004000C, &DicomWalk::collect_grid_frame_offsets},
    {0x00280030, &DicomWalk::collect_pixel_spacing},    {0x00020002, &DicomWalk::collect_sop_class},
    {0x00080016, &DicomWalk::collect_sop_class},
};

void DicomWalk::collect_top_level() {
  for (const CollectedTag& t : k_collected)
    if (t.tag == el_.tag_number) (this->*t.collect)();
}

void DicomWalk::collect_samples() { image_.samples = us(); }

/// GDCM reads 2 bytes of any length.
void DicomWalk::collect_rows_columns() {
  const bool rows = el_.element == 0x0010;
  if (el_.length != 2)
    throw InputError(source_, el_.tag, fmt::format("{} is not a 2-byte US in {}", rows ? "Rows" : "Columns", file_));
  (rows ? image_.rows : image_.columns) = us();
}

/// GDCM's ReadACRNEMAImage handles ImageDimensions 2 and 3 and otherwise asserts on any
/// RecognitionCode but "ACR-NEMA 1.0/2.0" (found by fuzz_dicom).
void DicomWalk::collect_image_dimensions() {
  if (el_.length == 2 && us() != 2 && us() != 3)
    throw InputError(source_, el_.tag, fmt::format("ImageDimensions {} (expected 2 or 3) in {}", us(), file_));
}

/// RecognitionCode (ACR-NEMA, retired).
void DicomWalk::collect_recognition_code() {
  if (el_.length == 0 || el_.length > 64) return;
  const std::string code = value_string();
  if (!code.empty() && code != "ACR-NEMA 1.0" && code != "ACR-NEMA 2.0")
    throw InputError(source_, el_.tag,
                     fmt::format("RecognitionCode \"{}\" (expected ACR-NEMA 1.0 or 2.0) in {}",
                                 code.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ-. 0123456789") == std::string::npos
                                     ? code
                                     : std::string("(not text)"),
                                 file_));
}

void DicomWalk::collect_bits_allocated() { image_.bits = us(); }

void DicomWalk::collect_number_of_frames() {
  if (el_.length <= 16) {
    const std::string v = value_string();
    image_.frames = std::max(1L, std::strtol(v.c_str(), nullptr, 10));
  }
  number_of_frames_ = true;
}

void DicomWalk::collect_pixel_data() {
  if (!encapsulated_) image_.pixel_bytes = el_.length;
}

void DicomWalk::collect_bits_stored() { image_.bits_stored = us(); }

void DicomWalk::collect_pixel_representation() { image_.pixel_representation = us(); }

/// RescaleIntercept / RescaleSlope: a DS (PS3.5 6.2), a decimal number with blanks around
/// it; GDCM reads garbage as some number.
void DicomWalk::collect_rescale() {
  if (el_.length > 64) return;
  const std::string text = value_string();
  const bool intercept = el_.element == 0x1052;
  const std::size_t first = text.find_first_not_of(' ');
  const char* begin = text.c_str() + (first == std::string::npos ? text.size() : first);
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || std::string_view(end).find_first_not_of(' ') != std::string_view::npos ||
      text.find_first_not_of("0123456789+-.eE ") != std::string::npos || !std::isfinite(v)) {
    std::string shown; // control characters escaped
    for (const char c : text)
      shown += std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c)
                                                           : fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    throw InputError(source_, el_.tag,
                     fmt::format("{} \"{}\" is not a decimal number in {}",
                                 intercept ? "RescaleIntercept" : "RescaleSlope", shown, file_));
  }
  (intercept ? image_.intercept : image_.slope) = v;
}

/// focal reads scalar images only; GDCM asserts on a PALETTE COLOR image without its lookup
/// tables (found by fuzz_dicom), so colour is refused before GDCM sees it.
void DicomWalk::collect_photometric() {
  if (el_.length > 64) return;
  const std::string photometric = value_string();
  if (photometric != "MONOCHROME1" && photometric != "MONOCHROME2")
    throw InputError(source_, "PhotometricInterpretation",
                     fmt::format("colour DICOM images are not supported (expected MONOCHROME, got \"{}\") in {}",
                                 photometric, file_));
  image_.monochrome1 = photometric == "MONOCHROME1";
}

void DicomWalk::collect_grid_frame_offsets() {
  if (el_.length == 0) return;
  const std::string value = value_string();
  grid_frame_offsets_ = value.empty() ? 0 : 1 + static_cast<std::size_t>(std::count(value.begin(), value.end(), '\\'));
}

void DicomWalk::collect_pixel_spacing() {
  if (el_.length <= 64) facts_.pixel_spacing = value_string();
}

/// (0002,0002) MediaStorageSOPClassUID, else (0008,0016) SOPClassUID.
void DicomWalk::collect_sop_class() {
  if ((el_.tag_number == 0x00020002 || sop_class_.empty()) && el_.length <= 64) sop_class_ = value_string();
}

/// GDCM's PixelFormat asserts BitsStored <= BitsAllocated and HighBit < BitsStored; its
/// setters keep those only when BitsAllocated is non-zero (a missing BitsAllocated is 0
/// while BitsStored stays at its default 8: found by fuzz_dicom, crash-458d53ad). Checked
/// for every data set with Pixel Data, and for the file's data set if it has any of them.
void DicomWalk::check_pixel_module(const Frame& fr) {
  const bool top = fr.kind == Kind::dataset;
  if (!fr.pixel_data && !(top && (fr.bits_allocated || fr.bits_stored || fr.high_bit))) return;
  const std::string_view which = top ? "" : " (in a nested image)";
  if (!fr.bits_allocated)
    throw InputError(source_, "(0028,0100)", fmt::format("BitsAllocated is missing{} in {}", which, file_));
  const unsigned ba = *fr.bits_allocated;
  if (ba != 1 && ba != 8 && ba != 16 && ba != 32 && ba != 64)
    throw InputError(source_, "(0028,0100)",
                     fmt::format("BitsAllocated {}{} (expected 1, 8, 16, 32 or 64) in {}", ba, which, file_));
  if (fr.bits_stored && (*fr.bits_stored == 0 || *fr.bits_stored > ba))
    throw InputError(
        source_, "(0028,0101)",
        fmt::format("BitsStored {}{} (expected 1..BitsAllocated {}) in {}", *fr.bits_stored, which, ba, file_));
  if (fr.high_bit && *fr.high_bit >= ba)
    throw InputError(source_, "(0028,0102)",
                     fmt::format("HighBit {}{} (expected < BitsAllocated {}) in {}", *fr.high_bit, which, ba, file_));
  // GDCM masks unused high bits only in 16-bit words; for wider pixels its RAW codec asserts
  // in ImageCodec::DoOverlayCleanup (fuzz_dicom, crash-dcd95f63).
  if (ba > 16 && fr.bits_stored && *fr.bits_stored != ba)
    throw InputError(source_, "(0028,0101)",
                     fmt::format("BitsStored {}{} with BitsAllocated {}: unused bits in pixels wider than 16 bits "
                                 "are not supported (GDCM cannot mask them) in {}",
                                 *fr.bits_stored, which, ba, file_));
  if (top) facts_.bits_allocated = ba;
}

void DicomWalk::check_image() const {
  // GDCM inverts MONOCHROME1 pixels to MONOCHROME2 for ITK and asserts on signed 16-bit
  // pixels with BitsStored 12 (ImageCodec::DoInvertMonochrome; fuzz_dicom, crash-f0c499a8).
  if (image_.monochrome1 && image_.pixel_representation != 0 && image_.bits == 16 && image_.bits_stored == 12)
    throw InputError(
        source_, "(0028,0101)",
        fmt::format("signed 12-bit MONOCHROME1 pixels are not supported (GDCM cannot invert them) in {}", file_));
  check_rescale();
  // Native Pixel Data shorter than the image it describes: GDCM's RAW codec copies the
  // image's size from it and reads past its buffer (heap overflow, found by fuzz_dicom).
  if (image_.pixel_bytes) {
    const std::uint64_t bits = static_cast<std::uint64_t>(image_.rows) * image_.columns * image_.samples *
                               static_cast<std::uint64_t>(image_.frames) * image_.bits;
    if (*image_.pixel_bytes < (bits + 7) / 8)
      throw InputError(source_, "(7FE0,0010)",
                       fmt::format("Pixel Data holds {} bytes but Rows × Columns × SamplesPerPixel × "
                                   "NumberOfFrames × BitsAllocated ({} × {} × {} × {} × {} bits) needs {} in {}",
                                   *image_.pixel_bytes, image_.rows, image_.columns, image_.samples, image_.frames,
                                   image_.bits, (bits + 7) / 8, file_));
  }
}

/// ITK's GDCMImageIO asserts that the type the rescale maps the stored range into (GDCM's
/// Rescaler: the smallest integer type holding slope·[min, max] + intercept, float when
/// slope or intercept is fractional) is not smaller than the stored type (found by
/// fuzz_dicom: BitsStored 1 of 16 with a slope of 2).
void DicomWalk::check_rescale() const {
  const Image& image = image_;
  if (!image.bits || !image.bits_stored || (image.slope == 1.0 && image.intercept == 0.0) ||
      image.slope != std::floor(image.slope) || image.intercept != std::floor(image.intercept) ||
      image.bits_stored > 32)
    return;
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
    throw InputError(source_, "(0028,1053)",
                     fmt::format("RescaleSlope {} and RescaleIntercept {} map the {}-bit stored range into {}-bit "
                                 "values, narrower than BitsAllocated {}: ITK cannot read this rescale in {}",
                                 image.slope, image.intercept, image.bits_stored, out_bits, image.bits, file_));
}

/// RT Dose: GDCM takes the slice spacing from GridFrameOffsetVector and reads
/// NumberOfFrames and the first two offsets there without looking whether they exist
/// (gdcm::ImageHelper::GetSpacingValue asserts: pydicom's rtdose_1frame.dcm, a single frame
/// without NumberOfFrames, aborted focal).
void DicomWalk::check_rt_dose() const {
  if (sop_class_ != "1.2.840.10008.5.1.4.1.1.481.2" || !grid_frame_offsets_) return;
  if (!number_of_frames_)
    throw InputError(source_, "(0028,0008)",
                     fmt::format("RT Dose with a GridFrameOffsetVector (3004,000C) but no NumberOfFrames: GDCM "
                                 "cannot read such a file (expected NumberOfFrames with one offset per frame) in {}",
                                 file_));
  if (*grid_frame_offsets_ < 2)
    throw InputError(source_, "(3004,000C)",
                     fmt::format("GridFrameOffsetVector has {} value(s) (GDCM needs at least 2) in {}",
                                 *grid_frame_offsets_, file_));
}

} // namespace focal::detail
