// The VR checks of the DICOM element walk: GDCM asserts on some VRs it does not expect.
#include <focal/io/dicom_vr.h>

#include <algorithm>
#include <iterator>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmVR.h>

namespace focal::detail {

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

// The groups are those of image pixel, frame of reference, acquisition, NM/PET, RT image and
// dose: gdcm::Attribute asserts that the file's VR and the dictionary's are compatible
// (fuzz_dicom, crash-9e60dfbe: FrameIncrementPointer (0028,0009) as IS instead of AT).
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

bool is_long_vr(std::string_view vr) {
  static constexpr std::string_view long_vrs[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ",
                                                  "SV", "UC", "UN", "UR", "UT", "UV"};
  return std::find(std::begin(long_vrs), std::end(long_vrs), vr) != std::end(long_vrs);
}

bool is_short_vr(std::string_view vr) {
  static constexpr std::string_view short_vrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO",
                                                   "LT", "PN", "SH", "SL", "SS", "ST", "TM", "UI", "UL", "US"};
  return std::find(std::begin(short_vrs), std::end(short_vrs), vr) != std::end(short_vrs);
}

} // namespace focal::detail
