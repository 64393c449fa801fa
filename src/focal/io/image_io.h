#pragma once
// Image files: PNG (8-bit sRGB) through libpng, EXR (linear half/float RGBA) through
// OpenEXR. Writes are atomic: a temporary file in the same folder, renamed on success.
#include <string>

#include <focal/core/image.h>

namespace focal {

/// Writes a finished image (already over its background) as 8-bit sRGB RGBA PNG.
void write_png(const std::string& path, const Image& image);
/// Writes linear premultiplied float RGBA as EXR.
void write_exr(const std::string& path, const Image& image);
/// Picks PNG or EXR by extension (.png, .exr); InputError for anything else.
void write_image(const std::string& path, const Image& image);
/// Reads a PNG (sRGB → linear, premultiplied) or an EXR (linear RGBA).
Image read_image(const std::string& path);

} // namespace focal
