#include <focal/backends/cpu/cpu_renderer.h>

#include <focal/backends/cpu/occlusion_field.h>
#include <focal/backends/cpu/slice_compositor.h>
#include <focal/frame/sample_shader.h>

namespace focal::cpu {

namespace {

class CpuRenderer final : public Renderer {
public:
  std::string_view name() const override { return "cpu"; }
  bool draws_blur_levels(const FrameSetup& /*frame*/) const override { return true; }

protected:
  Image draw(const FrameSetup& frame, const Volume& volume, const ProgressCallback& progress) override {
    const GradientField* gradients = nullptr;
    if (frame.shading.precomputed_gradients) {
      if (!m_gradients.computed_from(volume)) m_gradients = GradientField(volume);
      gradients = &m_gradients;
    }
    if (!m_minmax.computed_from(volume)) m_minmax = MinMaxGrid(volume);
    const OccupancyGrid occupancy(m_minmax, frame.lut);
    const SampleShader shader(frame, volume, gradients, &occupancy);
    const OcclusionField* occlusion = nullptr;
    if (frame.shading.settings.occlusion != OcclusionModel::none) {
      m_occlusion.compute(frame, shader, volume.geometry);
      occlusion = &m_occlusion;
    }
    Image image = !frame.dof          ? composite_no_dof(frame, shader, volume.geometry, occlusion)
                  : tilted_dof(frame) ? composite_dof_tilted(frame, shader, volume.geometry, occlusion)
                                      : composite_dof(frame, shader, volume.geometry, occlusion);
    if (progress) progress(1.0);
    return image;
  }

private:
  GradientField m_gradients;  // cached across frames for the same Volume::key()
  MinMaxGrid m_minmax;        // likewise; the occupancy derived from it follows the TF
  OcclusionField m_occlusion; // its planes' storage, kept across frames
};

} // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

} // namespace focal::cpu
