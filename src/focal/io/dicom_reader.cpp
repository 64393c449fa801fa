// DICOM series: a folder of slices (GDCMSeriesFileNames groups and orders them by
// ImagePositionPatient), or one (multi-frame) file. Each slice is read with GDCMImageIO,
// which applies RescaleSlope/RescaleIntercept, so values arrive in data units (e.g. HU).
//
// World space is DICOM's patient space (LPS: +x left, +y posterior, +z superior, mm) as
// the file states it: origin = ImagePositionPatient of the first slice, direction columns
// = ImageOrientationPatient row/column cosines and the slice normal, slice spacing = the
// distance between consecutive positions along that normal (docs/design.md §1).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include <glm/geometric.hpp>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>

#include <focal/core/error.h>
#include <focal/io/dicom_walk.h>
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

struct Series {
  VolumeInfo info;
  std::vector<Slice> slices;                ///< sorted along the slice normal
  VoxelType read_type = VoxelType::float32; ///< type GDCMImageIO::Read writes (after rescale)
  int slice_depth = 1;                      ///< frames per file (1 for a classic series)
  DicomFacts facts;                         ///< of the first file
};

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

/// The files of the series at `path`: the one file, or the largest series of a folder.
std::vector<std::string> series_files(const std::string& path) {
  if (!std::filesystem::is_directory(path)) return {path};
  // GDCM's scanner parses every file of the folder: check the DICOM ones first (files
  // without the "DICM" magic are not walked: a readme.txt is no error).
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
    if (!entry.is_regular_file(ec)) continue;
    char magic[4] = {};
    const File f = open_file(entry.path());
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
  std::vector<std::string> files;
  for (const auto& uid : uids) {
    auto candidate = names->GetFileNames(uid);
    if (candidate.size() > files.size()) files = candidate;
  }
  return files;
}

Series scan_series(const std::string& path) {
  Series s;
  const std::vector<std::string> files = series_files(path);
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
  s.info.compression = trim_end(first->GetValueFromTag("0002|0010", syntax) ? syntax : "unknown", dicom_padding);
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
      } else {
        io->Read(buffer.data());
        fix_pixels(buffer.data(), slice_voxels, s.read_type, header.facts);
        convert_to_float(buffer.data(), s.read_type, native_endian(), slice_voxels, 1.0, 0.0,
                         out.data<float>() + k * slice_voxels);
      }
      if (options.progress) options.progress(static_cast<double>(k + 1) / static_cast<double>(s.slices.size() + 1));
    }
    return make_volume(s.info, frame, std::move(out));
  } catch (const itk::ExceptionObject& e) {
    throw InputError(path, std::string("ITK could not read the DICOM data: ") + e.GetDescription());
  }
}

} // namespace focal::detail
