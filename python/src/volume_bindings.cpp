// focal.Volume: numpy arrays in (zero-copy where the dtype is one focal keeps as stored), file
// volumes through read_volume, and the voxels back out as a read-only numpy view.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <glm/matrix.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <unistd.h>

#include <focal/frame/demo_scene.h>
#include <focal/io/volume_reader.h>
#include <focal/volume/histogram.h>
#include <focal/volume/volume.h>

#include "bindings.h"
#include "interrupt.h"

namespace py = pybind11;

namespace focal::python {

namespace {

using Vec3 = std::array<double, 3>;

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) out += (i ? ", " : "") + std::to_string(a.shape(i));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

/// The VoxelType numpy's `dtype` is kept as (VoxelBuffer::storage_type), if any.
std::optional<VoxelType> stored_as_is(const py::dtype& dtype) {
  for (VoxelType t : {VoxelType::uint8, VoxelType::int8, VoxelType::uint16, VoxelType::int16, VoxelType::float32})
    if (visit_voxel_type(t, [&](auto tag) { return dtype.equal(py::dtype::of<typename decltype(tag)::type>()); }))
      return t;
  return std::nullopt;
}

/// The file type recorded for a numpy dtype (Volume::stored_type).
VoxelType recorded_type(const py::dtype& dtype) {
  for (VoxelType t : {VoxelType::uint8, VoxelType::int8, VoxelType::uint16, VoxelType::int16, VoxelType::uint32,
                      VoxelType::int32, VoxelType::float32, VoxelType::float64})
    if (visit_voxel_type(t, [&](auto tag) { return dtype.equal(py::dtype::of<typename decltype(tag)::type>()); }))
      return t;
  return VoxelType::float32;
}

/// Whether the VoxelBuffer::k_padding bytes after `end` can be read: they lie in the page of
/// the last voxel (memory is mapped, and protected, in whole pages).
bool padding_readable(const void* end) {
  static const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto last = reinterpret_cast<std::uintptr_t>(end) - 1;
  return last / page == (last + VoxelBuffer::k_padding) / page;
}

/// Keeps a Python object alive from C++ (a view's owner), releasing it with the GIL.
std::shared_ptr<const void> keep_alive(py::object object) {
  return {object.release().ptr(), [](const void* p) {
            if (!Py_IsInitialized()) return;
            const py::gil_scoped_acquire gil;
            Py_DECREF(static_cast<PyObject*>(const_cast<void*>(p)));
          }};
}

glm::dvec3 finite_vec3(const Vec3& v, const char* name, bool positive) {
  for (double x : v) {
    if (!std::isfinite(x)) throw py::value_error(fmt::format("{}: expected finite numbers, got {}", name, x));
    if (positive && x <= 0.0) throw py::value_error(fmt::format("{}: expected numbers > 0, got {}", name, x));
  }
  return {v[0], v[1], v[2]};
}

glm::dmat3 direction_matrix(const std::optional<py::array_t<double, py::array::forcecast>>& given) {
  if (!given) return glm::dmat3(1.0);
  const auto& d = *given;
  if (d.ndim() != 2 || d.shape(0) != 3 || d.shape(1) != 3)
    throw py::value_error("direction: expected a 3x3 matrix, got shape " + shape_text(d));
  glm::dmat3 out;
  const auto r = d.unchecked<2>();
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      if (!std::isfinite(r(row, col))) throw py::value_error("direction: expected finite numbers");
      out[col][row] = r(row, col); // glm is column-major; column c is index axis c's direction
    }
  if (std::abs(glm::determinant(out)) < 1e-12) throw py::value_error("direction: the matrix is singular");
  return out;
}

Volume volume_from_array(py::handle object, const Vec3& spacing_zyx, const Vec3& origin,
                         const std::optional<py::array_t<double, py::array::forcecast>>& direction,
                         std::optional<bool> copy) {
  const py::array array = py::array::ensure(object);
  if (!array) throw py::type_error("focal.Volume: expected a 3D numpy array (nz, ny, nx)");
  if (array.ndim() != 3)
    throw py::value_error("focal.Volume: expected a 3D array (nz, ny, nx), got shape " + shape_text(array));
  for (int i = 0; i < 3; ++i)
    if (array.shape(i) == 0)
      throw py::value_error("focal.Volume: every axis needs at least one voxel, got shape " + shape_text(array));
  for (int i = 0; i < 3; ++i)
    if (array.shape(i) > std::numeric_limits<int>::max())
      throw py::value_error("focal.Volume: an axis is too long, shape " + shape_text(array));
  const char kind = array.dtype().kind();
  if (kind != 'u' && kind != 'i' && kind != 'f')
    throw py::type_error("focal.Volume: unsupported dtype " + py::str(array.dtype()).cast<std::string>() +
                         " (expected an integer or floating-point type)");

  Volume volume;
  volume.geometry.dims = {static_cast<int>(array.shape(2)), static_cast<int>(array.shape(1)),
                          static_cast<int>(array.shape(0))};
  const glm::dvec3 s = finite_vec3(spacing_zyx, "spacing", true);
  volume.geometry.spacing = {s.z, s.y, s.x};
  volume.geometry.origin = finite_vec3(origin, "origin", false);
  volume.geometry.direction = direction_matrix(direction);
  volume.stored_type = recorded_type(array.dtype());
  volume.format = "numpy";

  // zero-copy: a type kept as stored, in native order, C-contiguous, aligned, readable padding
  const std::optional<VoxelType> as_is = stored_as_is(array.dtype());
  const auto* data = static_cast<const std::byte*>(array.data());
  std::string why_not;
  if (!as_is)
    why_not = "dtype " + py::str(array.dtype()).cast<std::string>() + " is converted to float32";
  else if (!(array.flags() & py::array::c_style))
    why_not = "the array is not C-contiguous";
  else if (!(array.flags() & py::detail::npy_api::NPY_ARRAY_ALIGNED_))
    why_not = "the array is not aligned";
  else if (!padding_readable(data + array.nbytes()))
    why_not = "the array ends too close to a memory page's end for focal's SIMD loads";
  if (copy == false && !why_not.empty())
    throw py::value_error("focal.Volume: cannot share memory (copy=False): " + why_not);

  const std::size_t count = static_cast<std::size_t>(array.size());
  if (why_not.empty() && copy != true) {
    volume.voxels = VoxelBuffer::view(*as_is, count, data, keep_alive(py::reinterpret_borrow<py::object>(array)));
  } else {
    const VoxelType type = as_is.value_or(VoxelType::float32);
    volume.voxels = VoxelBuffer(type, count);
    const py::dtype target =
        visit_stored_type(type, [](auto tag) { return py::dtype::of<typename decltype(tag)::type>(); });
    // numpy converts and reorders straight into the buffer
    py::array out(target, {array.shape(0), array.shape(1), array.shape(2)}, {},
                  static_cast<void*>(volume.voxels.bytes()), py::none());
    py::module_::import("numpy").attr("copyto")(out, array, py::arg("casting") = "unsafe");
  }
  volume.update_range();
  if (volume.range.min == 0.0 && volume.range.max == 0.0 && kind == 'f') {
    bool any_finite = false;
    volume.voxels.for_each_value([&](float v) { any_finite = any_finite || std::isfinite(v); });
    if (!any_finite) throw py::value_error("focal.Volume: the array has no finite value (every voxel NaN or infinite)");
  }
  return volume;
}

py::dtype stored_dtype(const Volume& v) {
  return visit_stored_type(v.voxels.type(), [](auto tag) { return py::dtype::of<typename decltype(tag)::type>(); });
}

} // namespace

void bind_volume(py::module_& m) {
  py::class_<Volume, std::shared_ptr<Volume>>(m, "Volume", "A 3D scalar volume (the C++ side of focal.Volume)")
      .def(py::init(&volume_from_array), py::arg("array"), py::arg("spacing") = Vec3{1, 1, 1},
           py::arg("origin") = Vec3{0, 0, 0}, py::arg("direction") = py::none(), py::arg("copy") = py::none())
      .def_property_readonly(
          "array",
          [](py::object self) {
            const auto& v = self.cast<const Volume&>();
            const glm::ivec3 d = v.dims();
            py::array out(stored_dtype(v), {d.z, d.y, d.x}, {}, v.voxels.bytes(), self);
            out.attr("setflags")(py::arg("write") = false);
            return out;
          },
          "The voxels as stored, shape (nz, ny, nx), a read-only view")
      .def_property_readonly("shape",
                             [](const Volume& v) { return py::make_tuple(v.dims().z, v.dims().y, v.dims().x); })
      .def_property_readonly("spacing",
                             [](const Volume& v) {
                               const auto& s = v.geometry.spacing;
                               return py::make_tuple(s.z, s.y, s.x);
                             })
      .def_property_readonly("origin",
                             [](const Volume& v) {
                               const auto& o = v.geometry.origin;
                               return py::make_tuple(o.x, o.y, o.z);
                             })
      .def_property_readonly("direction",
                             [](const Volume& v) {
                               py::array_t<double> out({3, 3});
                               auto w = out.mutable_unchecked<2>();
                               for (int row = 0; row < 3; ++row)
                                 for (int col = 0; col < 3; ++col) w(row, col) = v.geometry.direction[col][row];
                               return out;
                             })
      .def_property_readonly("world_center",
                             [](const Volume& v) {
                               const glm::dvec3 c = v.geometry.world_center();
                               return py::make_tuple(c.x, c.y, c.z);
                             })
      .def_property_readonly("range", [](const Volume& v) { return py::make_tuple(v.range.min, v.range.max); })
      .def_property_readonly("scale", [](const Volume& v) { return v.voxels.scale(); })
      .def_property_readonly("offset", [](const Volume& v) { return v.voxels.offset(); })
      .def_property_readonly("stored_type", [](const Volume& v) { return std::string(to_string(v.stored_type)); })
      .def_property_readonly("is_view", [](const Volume& v) { return v.voxels.is_view(); })
      .def_readonly("format", &Volume::format)
      .def_readonly("path", &Volume::path)
      .def_readonly("frame", &Volume::frame)
      .def_readonly("frame_count", &Volume::frame_count)
      .def(
          "histogram",
          [](const Volume& v, int bins) {
            if (bins < 1) throw py::value_error("bins: expected an integer >= 1");
            const auto counts = value_histogram(v, bins);
            return py::array_t<std::uint64_t>(static_cast<py::ssize_t>(counts.size()),
                                              reinterpret_cast<const std::uint64_t*>(counts.data()));
          },
          py::arg("bins"))
      .def(
          "modified",
          [](Volume& v) {
            v.voxels.mark_changed();
            v.update_range();
          },
          "The array's memory was written: recompute the range, let renderers rebuild their caches");

  m.def(
      "read_volume",
      [](const std::string& path, int frame, std::optional<std::size_t> max_memory, py::object progress) {
        Progress watch(std::move(progress));
        ReadOptions options;
        options.frame = frame;
        options.max_memory = max_memory.value_or(0);
        options.progress = watch.callback();
        return std::make_shared<Volume>(watch.run([&] { return read_volume(path, options); }));
      },
      py::arg("path"), py::arg("frame") = 0, py::arg("max_memory") = py::none(), py::arg("progress") = py::none());
  m.def(
      "demo_volume", [](int size) { return std::make_shared<Volume>(make_demo_volume(size)); }, py::arg("size") = 160);
}

} // namespace focal::python
