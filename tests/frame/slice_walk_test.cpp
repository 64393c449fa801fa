// The slice walks that place a span's samples (backends/cpu/sample_shader.h).
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <focal/camera/camera.h>
#include <focal/frame/slice_walk.h>
#include <focal/volume/volume.h>

namespace focal {

// A row of SliceWalk must place every pixel where the camera and volume transforms put it:
// an oblique camera, a non-square image and a rotated, anisotropic, offset volume.
TEST(SliceWalk, RowsMatchTheCameraAndVolumeTransforms) {
  const Camera camera{{310.0, -140.0, 95.0}, {20.0, 35.0, -12.0}, {0.2, 0.1, 1.0}, 35.0};
  const View view = View::make(camera, 301, 173);
  VolumeGeometry geometry;
  geometry.dims = {120, 90, 60};
  geometry.spacing = {0.7, 1.3, 2.5};
  geometry.origin = {-40.0, 12.0, -30.0};
  geometry.direction = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.6, glm::normalize(glm::dvec3(1.0, -2.0, 0.5))));
  for (const double depth : {150.0, 283.7, 410.25}) {
    const SliceWalk slice(view, geometry, depth);
    for (const int y : {0, 1, 86, 172}) {
      const RowWalk row = slice.row(y);
      for (const int x : {0, 1, 150, 300}) {
        const glm::dvec3 world = view.to_world(depth * view.pixel_dir(x, y));
        const glm::dvec3 index = geometry.world_to_index(world);
        const glm::vec3 walked = row.index(x);
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(walked[k], index[k], 1e-3) << "depth " << depth << " pixel " << x << "," << y << " axis " << k;
        const glm::dvec3 to_eye = glm::normalize(view.eye - world);
        const glm::vec3 walked_to_eye = row.to_eye(x);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(walked_to_eye[k], to_eye[k], 1e-5);
      }
    }
  }
}

} // namespace focal
