#include <focal/backends/cpu/cpu_renderer.h>

#include <focal/backends/cpu/slice_compositor.h>
#include <focal/frame/sample_shader.h>

namespace focal::cpu {

namespace {

class CpuRenderer final : public Renderer {
public:
  std::string_view name() const override { return "cpu"; }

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
    Image image = !frame.dof          ? composite_no_dof(frame, shader, volume.geometry)
                  : tilted_dof(frame) ? composite_dof_tilted(frame, shader, volume.geometry)
                                      : composite_dof(frame, shader, volume.geometry);
    if (progress) progress(1.0);
    return image;
  }

private:
  GradientField m_gradients; // cached across frames for the same Volume::key()
  MinMaxGrid m_minmax;       // likewise; the occupancy derived from it follows the TF
};

} // namespace

std::unique_ptr<Renderer> make_cpu_renderer() { return std::make_unique<CpuRenderer>(); }

} // namespace focal::cpu
