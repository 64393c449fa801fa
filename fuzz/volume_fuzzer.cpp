// One harness for every volume format, compiled once and linked as fuzz_<format>; the
// executable's name picks how the input becomes a file: the whole file (nrrd, nifti, metaimage, dicom), a detached
// .nhdr header beside fixed data files (nhdr), a .nii.gz (nifti_gz: inputs without the
// gzip magic are compressed first, so both the header and the stream get fuzzed), or a
// raw file whose first line is its name (raw: `name_WxHxD_type.raw`).
//
// InputError (ResourceLimitError included) is the expected answer to a bad file; any other
// exception, a crash or a sanitizer report is a finding.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <itkObject.h>

#include <focal/core/error.h>
#include <focal/io/volume_reader.h>

#include "fuzz_files.h"
#include "support/gzip_bytes.h"

namespace {

using namespace focal;

/// "nrrd", "nhdr", "nifti", "nifti_gz", "metaimage", "raw" or "dicom": argv[0] without "fuzz_".
std::string k_target;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "focal fuzz finding: %s\n", what);
  std::abort();
}

/// What read_volume promises about a volume it returns (volume_reader.h).
void check_volume(const Volume& v, const VolumeInfo& info) {
  const glm::ivec3 d = v.dims();
  if (d.x <= 0 || d.y <= 0 || d.z <= 0) finding("non-positive dimensions");
  if (v.voxels.size() != static_cast<std::size_t>(d.x) * d.y * d.z) finding("voxel count differs from dims");
  if (d != info.geometry.dims) finding("read_volume and read_volume_info disagree on dims");
  if (!std::isfinite(v.range.min) || !std::isfinite(v.range.max) || v.range.min > v.range.max)
    finding("value range not finite or inverted");
  for (int axis = 0; axis < 3; ++axis)
    if (!(v.geometry.spacing[axis] > 0.0) || !std::isfinite(v.geometry.spacing[axis])) finding("bad spacing");
}

/// Writes the input the way the target's format wants it; returns the path to read.
std::string write_for_target(const std::uint8_t* data, std::size_t size) {
  if (k_target == "nifti_gz") {
    if (size >= 2 && data[0] == 0x1f && data[1] == 0x8b) return fuzz::write_input("input.nii.gz", data, size);
    const auto gz = test::gzip(data, size);
    return fuzz::write_input("input.nii.gz", gz.data(), gz.size());
  }
  if (k_target == "raw") {
    // First line: the file name (characters a file name may hold); the rest: the voxels.
    std::size_t eol = 0;
    while (eol < size && eol < 96 && data[eol] != '\n') ++eol;
    std::string name;
    for (std::size_t i = 0; i < eol; ++i) {
      const char c = static_cast<char>(data[i]);
      if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-') name += c;
    }
    const std::size_t skip = eol < size ? eol + 1 : eol;
    static std::string previous;
    if (!previous.empty()) std::filesystem::remove(previous);
    previous = fuzz::write_input("v" + name + ".raw", data + skip, size - skip);
    return previous;
  }
  const char* name = k_target == "nrrd"        ? "input.nrrd"
                     : k_target == "nhdr"      ? "input.nhdr"
                     : k_target == "nifti"     ? "input.nii"
                     : k_target == "metaimage" ? "input.mha"
                                               : "input.dcm";
  return fuzz::write_input(name, data, size);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char*** argv) {
  k_target = std::filesystem::path((*argv)[0]).filename().string();
  if (k_target.rfind("fuzz_", 0) == 0) k_target = k_target.substr(5);
  static constexpr std::string_view known[] = {"nrrd", "nhdr", "nifti", "nifti_gz", "metaimage", "raw", "dicom"};
  if (std::find(std::begin(known), std::end(known), k_target) == std::end(known)) {
    std::fprintf(stderr, "volume_fuzzer: unknown target \"%s\" (run it as fuzz_<format>)\n", k_target.c_str());
    std::exit(2);
  }
  itk::Object::GlobalWarningDisplayOff(); // ITK's warnings go to stderr and slow the runs
  if (k_target == "nhdr") {
    // The data files a fuzzed detached header may name: 4 KiB of voxels, raw and gzip.
    std::vector<std::uint8_t> voxels(4096);
    for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint8_t>(i * 7 + (i >> 8));
    fuzz::write_bytes(fuzz::scratch_dir() / "data.raw", voxels.data(), voxels.size());
    const auto gz = test::gzip(voxels.data(), voxels.size());
    fuzz::write_bytes(fuzz::scratch_dir() / "data.raw.gz", gz.data(), gz.size());
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_for_target(data, size);
  ReadOptions options;
  options.max_memory = fuzz::k_fuzz_max_memory;
  VolumeInfo info;
  try {
    info = read_volume_info(path, options);
  } catch (const InputError&) {
    return 0;
  }
  try {
    check_volume(read_volume(path, options), info);
  } catch (const InputError&) {
  }
  return 0;
}
