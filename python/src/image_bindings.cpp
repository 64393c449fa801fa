// Images: finishing (background, exposure, tone map), 8-bit sRGB, files and metrics, over the
// library's own functions so that Python and `focal render` / `focal compare` agree bit for bit.
#include <pybind11/stl.h>

#include <focal/core/image.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>
#include <focal/scene/scene.h>

#include "bindings.h"
#include "image_array.h"

namespace py = pybind11;

namespace focal::python {

void bind_image(py::module_& m) {
  m.def(
      "finish_image",
      [](py::handle image, const Scene& scene) { return to_array(finish_image(from_array(image), scene.render)); },
      py::arg("image"), py::arg("scene"),
      "The image over scene.render's background, with its exposure and tone map (what an EXR stores)");
  m.def(
      "to_srgb8",
      [](py::handle image) {
        const Image8 out = to_srgb8_rgba(from_array(image));
        py::array_t<std::uint8_t> a({py::ssize_t{out.height}, py::ssize_t{out.width}, py::ssize_t{4}});
        std::copy(out.data.begin(), out.data.end(), a.mutable_data());
        return a;
      },
      py::arg("image"), "8-bit sRGB RGBA, straight alpha, as a PNG stores it");
  m.def(
      "write_image", [](const std::string& path, py::handle image) { write_image(path, from_array(image)); },
      py::arg("path"), py::arg("image"));
  m.def(
      "read_image", [](const std::string& path) { return to_array(read_image(path)); }, py::arg("path"));
  m.def(
      "compare",
      [](py::handle a, py::handle b) {
        const ImageMetrics r = compare_images(from_array(a, "a"), from_array(b, "b"));
        return py::make_tuple(r.psnr_db, r.ssim);
      },
      py::arg("a"), py::arg("b"));
}

} // namespace focal::python
