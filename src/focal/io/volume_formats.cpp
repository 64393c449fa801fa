// The table of volume formats and the detection over it (folder, forced raw layout,
// extension, then magic bytes).
#include <focal/io/volume_format.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

#include <focal/core/error.h>
#include <focal/io/io_helpers.h>
#include <focal/io/volume_reader_detail.h>

namespace focal::detail {

namespace {

bool sniff_nrrd(std::string_view head) { return head.starts_with("NRRD"); }

bool sniff_dicom(std::string_view head) { return head.size() >= 132 && head.substr(128, 4) == "DICM"; }

/// sizeof_hdr (the first 4 bytes) is 348 (NIfTI-1) or 540 (NIfTI-2) in either byte order.
bool sniff_nifti(std::string_view head) {
  if (head.size() < 4) return false;
  const unsigned char* b = reinterpret_cast<const unsigned char*>(head.data());
  const unsigned le = b[0] | b[1] << 8 | b[2] << 16 | static_cast<unsigned>(b[3]) << 24;
  const unsigned be = b[3] | b[2] << 8 | b[1] << 16 | static_cast<unsigned>(b[0]) << 24;
  return le == 348 || be == 348 || le == 540 || be == 540;
}

constexpr std::array<std::string_view, 2> nrrd_extensions{".nrrd", ".nhdr"};
constexpr std::array<std::string_view, 1> dicom_extensions{".dcm"};
constexpr std::array<std::string_view, 4> nifti_extensions{".nii", ".nii.gz", ".hdr", ".img"};
constexpr std::array<std::string_view, 2> metaimage_extensions{".mhd", ".mha"};
constexpr std::array<std::string_view, 1> raw_extensions{".raw"};

// Sniffing order: NRRD, DICOM (its 128-byte preamble may begin like a NIfTI header), NIfTI.
const std::array<VolumeFormat, 5> formats{{
    {"NRRD", nrrd_extensions, sniff_nrrd, read_nrrd_info, read_nrrd},
    {"DICOM", dicom_extensions, sniff_dicom, read_dicom_info, read_dicom, true},
    {"NIfTI", nifti_extensions, sniff_nifti, read_nifti_info, read_nifti},
    {"MetaImage", metaimage_extensions, nullptr, read_metaimage_info, read_metaimage},
    {"raw", raw_extensions, nullptr, read_raw_info, read_raw, false, true},
}};

/// First 132 bytes, for magic numbers (NRRD, NIfTI sizeof_hdr, DICOM "DICM" at 128).
std::string head_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(132, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

const VolumeFormat* find_format(auto&& matches) {
  const auto it = std::find_if(formats.begin(), formats.end(), matches);
  return it == formats.end() ? nullptr : &*it;
}

} // namespace

std::span<const VolumeFormat> volume_formats() { return formats; }

const VolumeFormat& detect_volume_format(const std::string& path, const ReadOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "file not found");
  if (std::filesystem::is_directory(path, ec))
    if (const VolumeFormat* f = find_format([](const VolumeFormat& entry) { return entry.reads_folders; })) return *f;
  if (options.raw)
    if (const VolumeFormat* f = find_format([](const VolumeFormat& entry) { return entry.reads_raw_layout; }))
      return *f;
  const std::string name = to_lower(std::filesystem::path(path).filename().string());
  const auto has_extension = [&](const VolumeFormat& f) {
    return std::any_of(f.extensions.begin(), f.extensions.end(),
                       [&](std::string_view extension) { return std::string_view(name).ends_with(extension); });
  };
  if (const VolumeFormat* f = find_format(has_extension)) return *f;
  const std::string head = head_bytes(path);
  if (const VolumeFormat* f = find_format([&](const VolumeFormat& entry) { return entry.sniff && entry.sniff(head); }))
    return *f;
  throw InputError(path,
                   "unknown volume format (expected .nrrd/.nhdr, .nii/.nii.gz/.hdr, .mhd/.mha, a DICOM "
                   "folder, or a raw file with --dims WxHxD --type T or a name like head_256x256x128_uint16.raw)");
}

} // namespace focal::detail
