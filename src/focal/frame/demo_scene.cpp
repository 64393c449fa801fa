#include <focal/frame/demo_scene.h>

namespace focal {

Scene make_demo_scene() {
  Scene scene;
  scene.volume.demo = true;
  auto& tf = scene.transfer_function;
  tf.kind = TfKind::one_d;
  tf.tf1d.points = {
      {0.00, {0.0f, 0.0f, 0.0f, 0.0f}},   {0.12, {0.2f, 0.4f, 1.0f, 0.0f}}, {0.24, {0.3f, 0.6f, 1.0f, 0.035f}},
      {0.34, {0.3f, 0.6f, 1.0f, 0.035f}}, {0.45, {1.0f, 0.6f, 0.3f, 0.0f}}, {0.60, {1.0f, 0.7f, 0.4f, 1.0f}},
      {1.00, {1.0f, 0.95f, 0.85f, 1.0f}},
  };
  scene.shading.model = ShadingModel::phong;
  scene.camera.fov_y = 30.0;
  scene.camera_fit = NamedView::anterior;
  scene.dof.enabled = true;
  scene.dof.mode = DofMode::calibrated;
  scene.dof.focus = glm::dvec3(88, 80, 86);
  scene.dof.rate = 0.04;
  scene.dof.grid = 2;
  scene.render.width = 512;
  scene.render.height = 512;
  scene.render.background = {0.05f, 0.05f, 0.07f, 1.0f};
  return scene;
}

} // namespace focal
