#pragma once
// The rasterised transfer function (TfLut) as an RGBA32F 2D texture (value × |∇v|; one
// row for a 1D TF), re-uploaded only when the table changes. With pre-integration its
// gradient_bins rows are followed by as many of PreintegratedTf::prefix, then of ::node.
#include <focal/backends/gl/gl_objects.h>
#include <focal/volume/preintegrated_tf.h>
#include <focal/volume/transfer_function.h>

namespace focal::gl {

class TfTexture {
public:
  /// Uploads `lut` unless it equals the resident table.
  void update(const TfLut& lut, const PreintegratedTf& preint);
  /// Texels are fetched with texelFetch and interpolated in the shader exactly as
  /// TfLut::lookup does (bin centres, clamped to the edge bins).
  GLuint id() const { return m_texture.id(); }
  /// Uploads so far (tests check that an unchanged TF is not uploaded again).
  int upload_count() const { return m_uploads; }

private:
  Texture m_texture;
  std::vector<glm::vec4> m_resident; ///< the texels uploaded
  int m_width = 0;
  int m_uploads = 0;
};

} // namespace focal::gl
