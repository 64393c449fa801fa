// The rows of the built-in key table, section by section, in the order docs/scene-format.md
// lists them. A row gives the key's path and field; its type follows from the field, the
// rest (range, flag, exclusive group, slider span, help) is stated here once.
#include <fmt/format.h>

#include <focal/scene/key_builder.h>
#include <focal/scene/scene.h>
#include <focal/scene/scene_keys.h>

namespace focal {

namespace {

using keys::field;
using keys::structured;
using R = NumberRange;

// A direction on the viewer's side of the image plane (view space, z toward the viewer).
std::string toward_viewer(const KeyValue& value) {
  const auto& v = std::get<glm::dvec3>(value);
  if (v.z > 0.0) return {};
  return fmt::format("must point toward the viewer (z > 0), got [{}, {}, {}]", v.x, v.y, v.z);
}

void add_volume_keys(SceneKeys& t) {
  t.add(field("volume.path", &Scene::volume, &VolumeSource::path)
            .optional()
            .type(KeyType::file)
            .exclusive("volume", 2)
            .get([](const Scene& s) { return s.volume.path.empty() ? KeyValue{} : KeyValue{s.volume.path}; })
            .default_text("unset: the volume given on the command line")
            .help("volume file or DICOM folder; a relative path is resolved against the scene file's folder"));
  t.add(field("volume.frame", &Scene::volume, &VolumeSource::frame)
            .optional()
            .range(R::at_least(0))
            .exclusive("volume", 2)
            .get([](const Scene& s) {
              return s.volume.path.empty() ? KeyValue{} : KeyValue{std::int64_t{s.volume.frame}};
            })
            .default_text("0")
            .help("frame of a time series"));
  t.add(field("volume.demo", &Scene::volume, &VolumeSource::demo)
            .optional()
            .exclusive("volume", 1)
            .get([](const Scene& s) { return s.volume.demo ? KeyValue{true} : KeyValue{}; })
            .default_text("false")
            .help("the built-in procedural demo volume instead of a file"));
}

void add_transfer_function_keys(SceneKeys& t) {
  const auto is_1d = [](const Scene& s) { return s.transfer_function.kind == TfKind::one_d; };
  t.add(field("transfer_function.type", &Scene::transfer_function, &TransferFunction::kind)
            .help("which list is used: points (1D) or primitives (2D)"));
  t.add(structured("transfer_function.points",
                   [is_1d](const Scene& s) { return is_1d(s) || !s.transfer_function.tf1d.points.empty(); })
            .exclusive("transfer_function.preset", 2)
            .type_text("array of ≤ 65536 points")
            .default_text("[]")
            .help("1D control points, piecewise linear, constant beyond the ends; sorted by value on reading"));
  t.add(structured("transfer_function.primitives",
                   [is_1d](const Scene& s) { return !is_1d(s) || !s.transfer_function.tf2d.primitives.empty(); })
            .type_text("array of ≤ 256 primitives")
            .default_text("[]")
            .help("2D widgets over (value, gradient magnitude), summed and clamped"));
  t.add(field("transfer_function.reference_length", &Scene::transfer_function, &TransferFunction::reference_length)
            .range(R::above(0.0))
            .default_text("the smallest voxel spacing")
            .help("world length over which alpha is defined (opacity correction)"));
  t.add(field("transfer_function.opacity_scale", &Scene::transfer_function, &TransferFunction::opacity_scale)
            .range(R::at_least(0.0))
            .unless_default()
            .slider(0.0, 2.0)
            .help("multiplies every opacity of the TF (clamped at 1): fades the whole TF in or out"));
  const auto never = [](const Scene&) { return false; };
  t.add(structured("transfer_function.paraview_preset", never)
            .exclusive("transfer_function.preset", 1)
            .type_text("path")
            .default_text("unset")
            .help("import the points from a ParaView preset file (relative to the scene file's folder)"));
  t.add(structured("transfer_function.preset_name", never)
            .exclusive("transfer_function.preset", 1)
            .type_text("string")
            .default_text("the first preset")
            .help("which preset of the file (its \"Name\")"));
  t.add(structured("transfer_function.preset_range", never)
            .exclusive("transfer_function.preset", 1)
            .type_text("[min, max], min < max")
            .default_text("the preset's own x values")
            .help("map the preset's x span onto this data range"));
}

void add_shading_keys(SceneKeys& t) {
  t.add(field("shading.model", &Scene::shading, &ShadingSettings::model).help("docs/design.md §2"));
  t.add(field("shading.ambient", &Scene::shading, &ShadingSettings::ambient)
            .range(R::at_least(0.0))
            .slider(0.0, 1.0)
            .help("k_a"));
  t.add(field("shading.diffuse", &Scene::shading, &ShadingSettings::diffuse)
            .range(R::at_least(0.0))
            .slider(0.0, 1.0)
            .help("k_d"));
  t.add(field("shading.specular", &Scene::shading, &ShadingSettings::specular)
            .range(R::at_least(0.0))
            .slider(0.0, 1.0)
            .help("k_s"));
  t.add(field("shading.shininess", &Scene::shading, &ShadingSettings::shininess)
            .range(R::at_least(0.0))
            .slider(1.0, 256.0, true)
            .help("Blinn-Phong exponent"));
  t.add(field("shading.gradients", &Scene::shading, &ShadingSettings::gradients)
            .help("central differences per sample, or once per volume"));
  t.add(field("shading.occlusion", &Scene::shading, &ShadingSettings::occlusion)
            .unless_default()
            .flag("--occlusion")
            .help("directional occlusion: light through a cone toward the eye (docs/design.md §2.1)"));
  t.add(field("shading.occlusion_angle", &Scene::shading, &ShadingSettings::occlusion_angle)
            .range(R::open(0.0, 90.0))
            .unless_default()
            .slider(5.0, 80.0)
            .flag("--occlusion-angle")
            .help("the occlusion cone's half-angle θ, degrees"));
  t.add(field("shading.occlusion_grid", &Scene::shading, &ShadingSettings::occlusion_grid)
            .range(R::closed(1, k_max_occlusion_grid))
            .unless_default()
            .help("G of the G × G grid the occlusion gathers per slice (clipped to the disk)"));
  t.add(field("shading.occlusion_strength", &Scene::shading, &ShadingSettings::occlusion_strength)
            .range(R::unit())
            .unless_default()
            .slider(0.0, 1.0)
            .flag("--occlusion-strength")
            .help("how much of the occlusion the colour takes: 1 − strength·(1 − O)"));
  t.add(field("shading.occlusion_gather", &Scene::shading, &ShadingSettings::occlusion_gather)
            .unless_default()
            .flag("--occlusion-gather")
            .help("how occlusion passes from slice to slice: a disk mean (the 2009 paper) or one buffer per cone "
                  "ray, shifted along it (closer to the cone's straight rays)"));
  t.add(field("shading.occlusion_light", &Scene::shading, &ShadingSettings::occlusion_light)
            .unless_default()
            .check(toward_viewer)
            .flag("--occlusion-light")
            .help("view-space direction toward the occlusion's light at the image centre (x right, y up, z "
                  "toward the viewer; must have z > 0); [0, 0, 1] is the headlight"));
}

void add_camera_keys(SceneKeys& t) {
  t.add(field("camera.eye", &Scene::camera, &Camera::eye).exclusive("camera", 2).help("camera position, world"));
  t.add(field("camera.target", &Scene::camera, &Camera::target)
            .exclusive("camera", 2)
            .help("point looked at; must differ from eye"));
  t.add(field("camera.up", &Scene::camera, &Camera::up)
            .exclusive("camera", 2)
            .help("up direction; not zero, not parallel to target − eye"));
  t.add(field("camera.view", &Scene::camera_fit)
            .exclusive("camera", 1)
            .flag("--view")
            .default_text("\"anterior\" without eye, target, up")
            .help("fit the volume's box from this side (world axes: +x right, +y anterior, +z superior)"));
  t.add(field("camera.fov_y", &Scene::camera, &Camera::fov_y)
            .range(R::open(0.0, 180.0))
            .flag("--fov")
            .slider(5.0, 120.0)
            .help("vertical field of view, degrees"));
  const auto shift = R::closed(-k_max_shift, k_max_shift);
  t.add(field("camera.shift_x", &Scene::camera, &Camera::shift_x)
            .range(shift)
            .unless_default()
            .flag("--shift")
            .slider(-0.5, 0.5)
            .help("lens shift: the image window moves right by this fraction of the image width (docs/design.md §1)"));
  t.add(field("camera.shift_y", &Scene::camera, &Camera::shift_y)
            .range(shift)
            .unless_default()
            .flag("--shift")
            .slider(-0.5, 0.5)
            .help("lens shift: the image window moves up by this fraction of the image height"));
}

void add_lens_keys(SceneKeys& t) {
  t.add(field("dof.enabled", &Scene::dof, &DofSettings::enabled).flag("--dof").help("depth of field on or off"));
  t.add(field("dof.mode", &Scene::dof, &DofSettings::mode)
            .flag("--dof-mode")
            .help("the paper's incremental filter, or ours (docs/design.md §5)"));
  t.add(field("dof.focus", &Scene::dof, &DofSettings::focus)
            .exclusive("dof.plane", 2)
            .flag("--focus")
            .default_text("the volume's centre")
            .help("focus point, world; its view depth is z_f"));
  t.add(field("dof.R", &Scene::dof, &DofSettings::rate)
            .range(R::at_least(0.0))
            .exclusive("dof.aperture", 2)
            .flag("-R,--rate")
            .slider(0.0, 0.5, true)
            .help("circle-of-confusion rate: C = R·|z − z_f| (paper eq. 7); thin-lens aperture radius R·z_f"));
  t.add(field("dof.f_number", &Scene::dof, &DofSettings::f_number)
            .range(R::above(0.0))
            .exclusive("dof.aperture", 1)
            .flag("--f-number")
            .slider(1.4, 22.0, true)
            .help("the aperture as an f-number N instead of R: diameter A = f/N, R = A / (2·z_f)"));
  t.add(field("dof.focal_length", &Scene::dof, &DofSettings::focal_length)
            .range(R::above(0.0))
            .flag("--focal-length")
            .default_text("from camera.fov_y")
            .help("focal length f in mm; unset: the one giving the vertical field of view on a 36 × 24 mm sensor"));
  t.add(field("dof.world_unit_mm", &Scene::dof, &DofSettings::world_unit_mm)
            .range(R::above(0.0))
            .unless_default()
            .help("millimetres per world unit (the lens is in mm, the volume in world units)"));
  t.add(field("dof.grid", &Scene::dof, &DofSettings::grid)
            .range(R::closed(1, k_max_grid))
            .flag("--grid")
            .slider(1, 8)
            .help("n × n sample grid of the filter"));
}

void add_focal_plane_keys(SceneKeys& t) {
  const auto tilt = R::open(-90.0, 90.0);
  t.add(field("dof.tilt_x", &Scene::dof, &DofSettings::tilt_x)
            .range(tilt)
            .exclusive("dof.plane", 2)
            .unless_default()
            .flag("--tilt")
            .slider(-75.0, 75.0)
            .help("tilt of the plane of focus about the image's horizontal axis, degrees; positive: it recedes "
                  "towards the top (docs/design.md §4.6)"));
  t.add(field("dof.tilt_y", &Scene::dof, &DofSettings::tilt_y)
            .range(tilt)
            .exclusive("dof.plane", 2)
            .unless_default()
            .flag("--tilt")
            .slider(-75.0, 75.0)
            .help("tilt about the image's vertical axis, degrees; positive: it recedes towards the right"));
  t.add(structured("dof.focal_plane", [](const Scene& s) { return s.dof.focal_plane.has_value(); })
            .exclusive("dof.plane", 1)
            .type_text("[[x, y, z], [x, y, z], [x, y, z]]")
            .default_text("unset")
            .help("the plane of focus through three world points, instead of focus and tilt"));
  t.add(field("dof.axial_ca", &Scene::dof, &DofSettings::axial_ca)
            .range(R::closed(-k_max_axial_ca, k_max_axial_ca))
            .unless_default()
            .flag("--axial-ca")
            .slider(-0.1, 0.1)
            .help("axial chromatic aberration: red focuses at (1 + d)·z_f, blue at (1 − d)·z_f (docs/design.md §4.7)"));
  t.add(field("dof.lateral_ca", &Scene::dof, &DofSettings::lateral_ca)
            .range(R::closed(-k_max_lateral_ca, k_max_lateral_ca))
            .unless_default()
            .flag("--lateral-ca")
            .help("lateral chromatic aberration: the red image scaled by 1 + l about the optical centre, the blue "
                  "by 1 − l"));
  t.add(field("dof.aperture", &Scene::dof, &DofSettings::aperture)
            .unless_default()
            .flag("--aperture")
            .help("the iris: a plain disk, or an apodized lens whose blur is a Gaussian of the disk's variance "
                  "(what the reference traces; docs/design.md §5–6)"));
}

void add_render_keys(SceneKeys& t) {
  const auto size = R::closed(1, k_max_image_size);
  t.add(field("render.width", &Scene::render, &RenderSettings::width)
            .range(size)
            .flag("--width")
            .help("image width, pixels"));
  t.add(field("render.height", &Scene::render, &RenderSettings::height)
            .range(size)
            .flag("--height")
            .help("image height, pixels"));
  t.add(field("render.slice_distance", &Scene::render, &RenderSettings::slice_distance)
            .range(R::at_least(0.0))
            .flag("--slice-distance")
            .help("distance between slices, world units; 0: half the smallest voxel spacing"));
  t.add(field("render.classification", &Scene::render, &RenderSettings::classification)
            .unless_default()
            .flag("--classification")
            .help("the segment between two slices classified by the TF integrated along it through its values at "
                  "both ends and halfway (preintegrated) or at its one sample (post) (docs/design.md §2)"));
  t.add(field("render.background", &Scene::render, &RenderSettings::background)
            .help("straight RGBA; [r, g, b] has alpha 1"));
  t.add(field("render.renderer", &Scene::render, &RenderSettings::renderer)
            .flag("--renderer")
            .help("the renderer, by its name in the registry: the slice renderer on the CPU (cpu) or in OpenGL "
                  "(gl), or the thin-lens Monte Carlo reference (reference)"));
  t.add(field("render.lens_samples", &Scene::render, &RenderSettings::lens_samples)
            .range(R::at_least(1))
            .flag("--lens-samples")
            .slider(1, 1024, true)
            .help("reference renderer: lens samples per pixel (the most a pixel takes, with lens_noise)"));
  t.add(field("render.lens_noise", &Scene::render, &RenderSettings::lens_noise)
            .range(R::at_least(0.0))
            .flag("--lens-noise")
            .slider(0.0, 0.1)
            .help("reference renderer: 0 takes lens_samples per pixel; above 0, adaptive sampling stops a pixel "
                  "once its standard error is below this"));
  t.add(field("render.seed", &Scene::render, &RenderSettings::seed).help("reference renderer: random seed"));
  t.add(field("render.cull_occluded", &Scene::render, &RenderSettings::cull_occluded)
            .unless_default()
            .flag("--cull-occluded")
            .help("depth of field: skip back-set samples behind what the back set provably makes opaque (a "
                  "pre-pass that pays where a dense layer hides much; docs/design.md §4)"));
  t.add(field("render.blur_levels", &Scene::render, &RenderSettings::blur_levels)
            .range(R::closed(0, k_max_blur_levels))
            .flag("--blur-levels")
            .slider(0, k_max_blur_levels)
            .help("depth of field: how many coarser resolutions (1/2, 1/4, ...) a set's buffer may drop to where "
                  "the circle of confusion spans three or more of their pixels; 0: full resolution "
                  "(docs/design.md §4)"));
  t.add(field("render.coarse_shading", &Scene::render, &RenderSettings::coarse_shading)
            .unless_default()
            .flag("--coarse-shading")
            .help("depth of field: slices at a coarser level shade their samples at its resolution (a quarter of "
                  "the samples per level; features smaller than its pixels alias) instead of averaging "
                  "full-resolution samples (docs/design.md §4)"));
  t.add(field("render.gl_half_float", &Scene::render, &RenderSettings::gl_half_float)
            .unless_default()
            .flag("--gl-half-float")
            .help("GL renderer: RGBA16F colour buffers, as the paper used, instead of RGBA32F"));
  t.add(field("render.gl_hardware_filter", &Scene::render, &RenderSettings::gl_hardware_filter)
            .unless_default()
            .flag("--gl-hardware-filter")
            .help("GL renderer: the texture unit's bilinear filter for the DOF taps (faster, 8-bit weights) "
                  "instead of exact interpolation in the shader"));
  t.add(field("render.gl_separable_blur", &Scene::render, &RenderSettings::gl_separable_blur)
            .unless_default()
            .flag("--gl-separable-blur")
            .help("GL renderer: DOF filters of radius >= 2 px as an x and a y pass instead of one pass "
                  "(the same sum up to rounding)"));
  t.add(field("render.tonemap", &Scene::render, &RenderSettings::tonemap).flag("--tonemap").help("tone mapping"));
  t.add(field("render.exposure", &Scene::render, &RenderSettings::exposure)
            .range(R::above(0.0))
            .flag("--exposure")
            .slider(0.05, 8.0, true)
            .help("multiplies colour before tone mapping"));
}

} // namespace

const SceneKeys& SceneKeys::builtin() {
  static const SceneKeys table = [] {
    SceneKeys t;
    add_volume_keys(t);
    add_transfer_function_keys(t);
    add_shading_keys(t);
    add_camera_keys(t);
    add_lens_keys(t);
    add_focal_plane_keys(t);
    add_render_keys(t);
    return t;
  }();
  return table;
}

} // namespace focal
