#include "image_array.h"

#include <memory>
#include <string>

namespace py = pybind11;

namespace focal::python {

py::array_t<float> to_array(Image&& image) {
  auto owned = std::make_unique<Image>(std::move(image));
  const Image& im = *owned;
  const py::ssize_t h = im.height, w = im.width;
  float* data = im.pixels.empty() ? nullptr : const_cast<float*>(&im.pixels[0].x);
  py::capsule owner(owned.release(), [](void* p) { delete static_cast<Image*>(p); });
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "pixels are 4 packed floats");
  return py::array_t<float>({h, w, py::ssize_t{4}}, data, owner);
}

Image from_array(py::handle object, const char* name) {
  const py::array array = py::array::ensure(object);
  const auto shape_error = [&] {
    const py::object shape = array ? py::object(array.attr("shape")) : py::str("none");
    throw py::value_error(std::string(name) + ": expected an (H, W, 4) or (H, W, 3) array, got shape " +
                          py::str(shape).cast<std::string>());
  };
  if (!array || array.ndim() != 3 || (array.shape(2) != 3 && array.shape(2) != 4) || array.shape(0) == 0 ||
      array.shape(1) == 0)
    shape_error();
  const int h = static_cast<int>(array.shape(0)), w = static_cast<int>(array.shape(1));
  const int channels = static_cast<int>(array.shape(2));
  Image image(w, h);
  if (array.dtype().kind() == 'f') {
    const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
    const float* p = a.data();
    for (std::size_t i = 0; i < image.pixels.size(); ++i, p += channels)
      image.pixels[i] = glm::vec4(p[0], p[1], p[2], channels == 4 ? p[3] : 1.0f);
  } else if (array.dtype().equal(py::dtype::of<std::uint8_t>())) {
    const auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(array);
    const std::uint8_t* p = a.data();
    for (std::size_t i = 0; i < image.pixels.size(); ++i, p += channels) {
      const float alpha = channels == 4 ? p[3] / 255.0f : 1.0f;
      image.pixels[i] =
          glm::vec4(srgb8_to_linear(p[0]) * alpha, srgb8_to_linear(p[1]) * alpha, srgb8_to_linear(p[2]) * alpha, alpha);
    }
  } else {
    throw py::type_error(std::string(name) + ": expected a float or uint8 array, got dtype " +
                         py::str(array.dtype()).cast<std::string>());
  }
  return image;
}

} // namespace focal::python
