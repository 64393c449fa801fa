#pragma once
// focal::Image ↔ numpy: float32 arrays of shape (H, W, 4), linear premultiplied RGBA, row 0 at
// the top (docs/design.md §1).
#include <pybind11/numpy.h>

#include <focal/core/image.h>

namespace focal::python {

/// The image as an (H, W, 4) float32 array that owns it (no copy).
pybind11::array_t<float> to_array(Image&& image);

/// An Image from an (H, W, 4) or (H, W, 3) float array (alpha 1 for RGB), or a uint8 sRGB
/// array of those shapes (straight alpha, as to_srgb8 and PNG files hold it). ValueError naming
/// `name` for anything else.
Image from_array(pybind11::handle array, const char* name = "image");

} // namespace focal::python
