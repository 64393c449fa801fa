#pragma once
// Value representations the DICOM element walk checks before GDCM reads a file (internal).
#include <cstdint>
#include <string>
#include <string_view>

namespace focal::detail {

/// The VR (or "US/SS") of the image attributes GDCM reads through gdcm::Attribute; empty
/// for other tags.
std::string_view image_attribute_vr(std::uint32_t tag);

/// The VR GDCM's dictionary gives the tag when the file's explicit VR `vr` is not
/// compatible with it, in the groups whose attributes GDCM's ImageHelper reads through
/// gdcm::Attribute; empty when the VR is allowed, for unknown tags, and for other groups.
std::string dictionary_vr_mismatch(std::uint16_t group, std::uint16_t element, std::string_view vr);

/// Whether `vr` is a VR with a 4-byte length (after two reserved bytes), and whether it is
/// one with a 2-byte length: one of the two for every VR of the standard's list.
bool is_long_vr(std::string_view vr);
bool is_short_vr(std::string_view vr);

} // namespace focal::detail
