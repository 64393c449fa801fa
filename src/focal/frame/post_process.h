#pragma once
// The last step of every render: over the background, optional tone mapping (paper §3.1).
#include <focal/core/image.h>
#include <focal/scene/render_settings.h>

namespace focal {

/// Composites over settings.background, applies exposure and the tone map to colour;
/// the result is linear premultiplied RGBA ready for PNG (sRGB) or EXR.
Image finish_image(const Image& rendered, const RenderSettings& settings);

} // namespace focal
