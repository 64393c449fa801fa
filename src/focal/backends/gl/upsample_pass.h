#pragma once
// The GL pass that takes a DOF set's buffer from one resolution level to the next finer one
// (docs/design.md §4, "Levels"): upsample.frag, the same sum as kernels/upsample.h's
// upsample_2x, over the fine pixels the coarse content reaches.
#include <focal/backends/gl/gl_objects.h>
#include <focal/backends/gl/shader_programs.h>
#include <focal/frame/pixel_rect.h>

namespace focal::gl {

/// The fine pixels that the coarse pixels `coarse_content` reach (fine pixel 2i reads coarse i
/// and i − 1, 2i + 1 reads i and i + 1), clipped to the fine level's `width` × `height`.
PixelRect upsampled_rect(PixelRect coarse_content, int width, int height);

/// Draws the upsampled `coarse` texture into `fine` (a framebuffer of the next finer level,
/// `width` × `height`, ⌈·/2⌉ of which is the texture's size) over `rect` (upsampled_rect of the
/// coarse content); the fine pixels outside `rect` are left as they are. Leaves `coarse` bound
/// to FOCAL_UNIT_BUFFER, the viewport at the fine size and the programs' target size there too.
void draw_upsample(ShaderPrograms& programs, GLuint vertex_array, GLuint coarse, GLuint fine, int width, int height,
                   PixelRect rect);

} // namespace focal::gl
